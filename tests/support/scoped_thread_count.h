// D3D8CPU_THREADS set for the devices created while an object lives: the API
// reads it once, at CreateDevice, so tests that compare thread counts in one
// process set it around each device's creation and put the old value back.
#pragma once

#include <cstdlib>
#include <string>

namespace d3d8cpu::support {

class ScopedThreadCount {
public:
    explicit ScopedThreadCount(unsigned threads) {
        const char* old = std::getenv("D3D8CPU_THREADS");
        m_had = old != nullptr;
        if (m_had) m_old = old;
        setenv("D3D8CPU_THREADS", std::to_string(threads).c_str(), 1);
    }
    ~ScopedThreadCount() {
        if (m_had) {
            setenv("D3D8CPU_THREADS", m_old.c_str(), 1);
        } else {
            unsetenv("D3D8CPU_THREADS");
        }
    }
    ScopedThreadCount(const ScopedThreadCount&) = delete;
    ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;

private:
    bool m_had = false;
    std::string m_old;
};

}  // namespace d3d8cpu::support
