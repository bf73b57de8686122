// D3D8CPU_THREADS parsed into the renderer's thread count (device_threads.h).
#include "api/device_threads.h"

#include <cerrno>
#include <cstdlib>

#include "core/debug_log.h"
#include "core/worker_pool.h"

namespace d3d8cpu::api {

unsigned renderThreadOption(D3DDEVTYPE type, const char* value) {
    if (type == D3DDEVTYPE_REF) return 1;
    const unsigned all = core::resolveThreadCount(0);
    if (value == nullptr || *value == '\0') return all;
    char* end = nullptr;
    errno = 0;
    const long count = std::strtol(value, &end, 10);
    if (errno != 0 || *end != '\0' || count < 1) {
        core::debugLog("D3D8CPU_THREADS=%s is not a positive thread count; using %u (every core)", value, all);
        return all;
    }
    if (count > long(core::kMaxThreads)) {
        core::debugLog("D3D8CPU_THREADS=%s exceeds %u; using %u threads", value, core::kMaxThreads, core::kMaxThreads);
        return core::kMaxThreads;
    }
    return unsigned(count);
}

}  // namespace d3d8cpu::api
