// The device option for the renderer's thread count: the API layer reads
// D3D8CPU_THREADS when a device is created and passes it here (the pipeline
// never reads the environment).
#pragma once

#include <d3d8.h>

namespace d3d8cpu::api {

// Threads for a device of `type` given the variable's text (null: unset).
// Unset, empty or not a positive decimal number: every core (with a
// D3D8CPU_DEBUG line for a bad value); above core::kMaxThreads: that many.
// D3DDEVTYPE_REF: always 1 (the generic kernels on one thread).
unsigned renderThreadOption(D3DDEVTYPE type, const char* value);

}  // namespace d3d8cpu::api
