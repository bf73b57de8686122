// d3d8-bench: renders the scenes of SCENES.md through the public Direct3D 8
// API on a headless device and prints one JSON object per scene, e.g.
//   {"scene":"fill","width":1024,"height":768,"frames":40,"median_ms":12.3,...}
// Usage: d3d8-bench [--scene NAME[,NAME...]|all] [--width W] [--height H]
//                   [--frames N] [--min-time S] [--out DIR] [--threads N]
// --threads N sets the device option D3D8CPU_THREADS before CreateDevice.
// Fields beyond the frame time: "api_us_per_draw" and "api_cpu_us_per_draw",
// the wall and CPU time of the API thread in the scene's draw calls per draw;
// "cpu_ms", the CPU time of all the process's threads in the median frame
// (beside api_cpu_us_per_draw it shows how the threads share the work, which
// a busy machine's wall clock does not); "wait_ms", the time the process's
// threads waited in the kernel's run queue in the median frame (another
// program had the cores: the frame time then measures the machine's load);
// "busiest_ms", the median frame's largest CPU time of one thread (with two
// threads on two free cores the frame cannot be shorter).
#include <d3d8.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "png_io.h"
#include "scene.h"

namespace {

struct Options {
    std::vector<std::string> scenes;  // empty: all
    UINT width = 1024, height = 768;
    int frames = 20;
    double minTime = 2.0;
    std::string out;
    int threads = 0;  // 0: the device's default (D3D8CPU_THREADS, else every core)
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        const char* v = nullptr;
        if ((a == "--scene" || a == "--scenes") && (v = value())) {
            std::string list = v;
            for (size_t start = 0; start <= list.size();) {
                const size_t comma = std::min(list.find(',', start), list.size());
                const std::string name = list.substr(start, comma - start);
                if (!name.empty() && name != "all") o.scenes.push_back(name);
                start = comma + 1;
            }
        }
        else if (a == "--width" && (v = value())) o.width = UINT(std::atoi(v));
        else if (a == "--height" && (v = value())) o.height = UINT(std::atoi(v));
        else if (a == "--frames" && (v = value())) o.frames = std::atoi(v);
        else if (a == "--min-time" && (v = value())) o.minTime = std::atof(v);
        else if (a == "--out" && (v = value())) o.out = v;
        else if (a == "--threads" && (v = value())) o.threads = std::atoi(v);
        else return false;
    }
    return o.width > 0 && o.height > 0 && o.frames > 0 && o.threads >= 0;
}

struct Device {
    IDirect3D8* d3d = nullptr;
    IDirect3DDevice8* device = nullptr;
    ~Device() {
        if (device) device->Release();
        if (d3d) d3d->Release();
    }
};

// A headless windowed device: no window, the desktop format, D24S8.
bool createDevice(const Options& o, Device& d) {
    d.d3d = Direct3DCreate8(D3D_SDK_VERSION);
    if (!d.d3d) return false;
    D3DDISPLAYMODE mode;
    if (FAILED(d.d3d->GetAdapterDisplayMode(D3DADAPTER_DEFAULT, &mode))) return false;
    D3DPRESENT_PARAMETERS pp{};
    pp.BackBufferWidth = o.width;
    pp.BackBufferHeight = o.height;
    pp.BackBufferFormat = mode.Format;
    pp.BackBufferCount = 1;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    return SUCCEEDED(d.d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                         D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &d.device));
}

// CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID) or of the whole
// process (CLOCK_PROCESS_CPUTIME_ID), ms.
double cpuMs(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}
double threadCpuMs() { return cpuMs(CLOCK_THREAD_CPUTIME_ID); }

// What the kernel counts for each of the process's threads
// (/proc/self/task/*/schedstat): time on a core and time waiting runnable
// for one, ns, by thread id; empty where the kernel has no schedstat.
struct ThreadTimes {
    std::vector<std::pair<long, std::pair<double, double>>> byThread;  // tid -> (run, wait)
};
ThreadTimes threadTimes() {
    ThreadTimes t;
    std::error_code error;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", error)) {
        if (std::FILE* f = std::fopen((task.path() / "schedstat").c_str(), "r")) {
            unsigned long long run = 0, wait = 0;
            if (std::fscanf(f, "%llu %llu", &run, &wait) == 2)
                t.byThread.push_back({std::atol(task.path().filename().c_str()), {double(run), double(wait)}});
            std::fclose(f);
        }
    }
    return t;
}
// From two snapshots: the run-queue wait of all threads and the largest CPU
// time of one thread between them, ms.
void threadDeltas(const ThreadTimes& before, const ThreadTimes& after, double* waitMs, double* busiestMs) {
    *waitMs = 0;
    *busiestMs = 0;
    for (const auto& [tid, times] : after.byThread) {
        std::pair<double, double> start{0, 0};
        for (const auto& [tid0, times0] : before.byThread)
            if (tid0 == tid) start = times0;
        *waitMs += (times.second - start.second) * 1e-6;
        *busiestMs = std::max(*busiestMs, (times.first - start.first) * 1e-6);
    }
}

// One frame; `drawMs` / `drawCpuMs` receive the wall and CPU time the API
// thread spent in the scene's draw calls (and the state calls between them).
bool frame(IDirect3DDevice8* device, d3d8bench::Scene& scene, double* drawMs = nullptr, double* drawCpuMs = nullptr) {
    if (FAILED(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00202040, 1.0f, 0))) return false;
    if (FAILED(device->BeginScene())) return false;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuMs();
    const bool drawn = scene.draw(device);
    if (drawCpuMs) *drawCpuMs = threadCpuMs() - c0;
    if (drawMs) *drawMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (FAILED(device->EndScene())) return false;
    return drawn && SUCCEEDED(device->Present(nullptr, nullptr, nullptr, nullptr));
}

// The presented image (GetFrontBuffer gives the front buffer as A8R8G8B8).
bool writePicture(IDirect3DDevice8* device, const Options& o, const std::string& name) {
    D3DDISPLAYMODE mode;
    device->GetDisplayMode(&mode);
    IDirect3DSurface8* surface = nullptr;
    if (FAILED(device->CreateImageSurface(mode.Width, mode.Height, D3DFMT_A8R8G8B8, &surface))) return false;
    bool ok = SUCCEEDED(device->GetFrontBuffer(surface));
    D3DLOCKED_RECT rect;
    if (ok && SUCCEEDED(surface->LockRect(&rect, nullptr, D3DLOCK_READONLY))) {
        d3d8cpu::png::Image image;
        image.width = int(std::min(o.width, mode.Width));
        image.height = int(std::min(o.height, mode.Height));
        for (int y = 0; y < image.height; ++y) {
            const auto* row = reinterpret_cast<const uint32_t*>(static_cast<const BYTE*>(rect.pBits) + y * rect.Pitch);
            for (int x = 0; x < image.width; ++x) image.argb.push_back(row[x] | 0xFF000000u);
        }
        surface->UnlockRect();
        std::filesystem::create_directories(o.out);
        ok = d3d8cpu::png::write(o.out + "/" + name + ".png", image);
    } else {
        ok = false;
    }
    surface->Release();
    return ok;
}

double medianOf(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The thread count the device takes without --threads: D3D8CPU_THREADS if it
// is a positive number, else every core.
int threadsInEffect() {
    const char* value = std::getenv("D3D8CPU_THREADS");
    if (value && std::atoi(value) > 0) return std::min(std::atoi(value), 64);
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

void runScene(const Options& o, const std::string& name) {
    std::printf("{\"scene\":\"%s\",\"width\":%u,\"height\":%u,", name.c_str(), o.width, o.height);
    Device d;
    if (!createDevice(o, d)) {
        std::printf("\"skipped\":\"CreateDevice failed\"}\n");
        return;
    }
    auto scene = d3d8bench::makeScene(name);
    if (scene->textured() && !d3d8bench::texturesRender(d.device)) {
        std::printf("\"skipped\":\"texture sampling does not reach the draws yet\"}\n");
        return;
    }
    const std::string reason = scene->create(d.device, o.width, o.height);
    if (!reason.empty()) {
        std::printf("\"skipped\":\"%s\"}\n", reason.c_str());
        return;
    }
    for (int i = 0; i < 3; ++i) {
        if (!frame(d.device, *scene)) {
            std::printf("\"skipped\":\"a draw call failed\"}\n");
            return;
        }
    }
    if (const std::string why = scene->verify(d.device); !why.empty()) {
        std::printf("\"skipped\":\"%s\"}\n", why.c_str());
        return;
    }
    std::vector<double> times, drawTimes, drawCpuTimes, cpuTimes, waitTimes, busiestTimes;
    const auto start = std::chrono::steady_clock::now();
    while (int(times.size()) < o.frames ||
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < o.minTime) {
        const ThreadTimes before = threadTimes();
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpuMs(CLOCK_PROCESS_CPUTIME_ID);
        double drawMs = 0, drawCpuMs = 0;
        frame(d.device, *scene, &drawMs, &drawCpuMs);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        cpuTimes.push_back(cpuMs(CLOCK_PROCESS_CPUTIME_ID) - c0);
        drawTimes.push_back(drawMs);
        drawCpuTimes.push_back(drawCpuMs);
        double waitMs = 0, busiestMs = 0;
        threadDeltas(before, threadTimes(), &waitMs, &busiestMs);
        waitTimes.push_back(waitMs);
        busiestTimes.push_back(busiestMs);
    }
    const size_t n = times.size();
    const double median = medianOf(times);
    std::printf("\"frames\":%zu,\"median_ms\":%.3f,\"cpu_ms\":%.3f,\"wait_ms\":%.3f,\"busiest_ms\":%.3f,", n, median,
                medianOf(cpuTimes), medianOf(waitTimes), medianOf(busiestTimes));
    if (scene->pixels() > 0) {
        std::printf("\"mpix_per_s\":%.1f,", scene->pixels() / (median * 1e3));
    } else {
        std::printf("\"mpix_per_s\":null,");
    }
    // API-thread time per draw call: the median frame's draw section over the
    // frame's draw calls, wall clock (waits for room in the draw queue
    // included) and the API thread's CPU time. With one thread draws render
    // on the API thread, so both include the rendering.
    const double draws = double(scene->drawCalls());
    std::printf("\"triangles\":%ld,\"draw_calls\":%ld,\"api_us_per_draw\":%.3f,\"api_cpu_us_per_draw\":%.3f,"
                "\"threads\":%d}\n",
                scene->triangles(), scene->drawCalls(), medianOf(drawTimes) * 1e3 / draws,
                medianOf(drawCpuTimes) * 1e3 / draws, o.threads > 0 ? o.threads : threadsInEffect());
    std::fflush(stdout);
    if (!o.out.empty() && !writePicture(d.device, o, name)) std::fprintf(stderr, "d3d8-bench: cannot write %s.png\n", name.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) {
        std::fprintf(stderr,
                     "usage: d3d8-bench [--scene NAME[,NAME...]|all] [--width W] [--height H] [--frames N] "
                     "[--min-time S] [--out DIR] [--threads N]\n");
        return 2;
    }
    const auto& names = d3d8bench::sceneNames();
    for (const std::string& scene : o.scenes) {
        if (std::find(names.begin(), names.end(), scene) == names.end()) {
            std::fprintf(stderr, "d3d8-bench: unknown scene %s\n", scene.c_str());
            return 2;
        }
    }
    // The device option, read by CreateDevice.
    if (o.threads > 0) setenv("D3D8CPU_THREADS", std::to_string(o.threads).c_str(), 1);
    for (const std::string& name : names) {
        if (o.scenes.empty() || std::find(o.scenes.begin(), o.scenes.end(), name) != o.scenes.end()) runScene(o, name);
    }
    return 0;
}
