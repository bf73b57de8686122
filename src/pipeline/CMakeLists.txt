# The software pipeline. Kernels named *_avx2.cpp / *_avx512.cpp are built for
# AVX2 / AVX-512 and chosen at run time (SSE2 stays the baseline of every
# other file).
set_source_files_properties(vertex/tnl_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(pixel/sampler_fast_argb8_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(kernels/fused_fill_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(kernels/fused_quads_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(raster/batch_interpolator_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(kernels/fused_fill_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx512dq")
# The output fast paths: -fno-trapping-math lets the compiler turn the clamps
# (compare-and-select) into SIMD max/min. It changes no result -- rounding and
# operation order stay IEEE -- only whether floating-point exception flags
# are raised, which nothing reads.
set_source_files_properties(output/output_fast.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
d3d8cpu_layer(d3d8cpu_pipeline)
