# storesep_bench: one Google Benchmark binary, one source file per hot path.
#   cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSTORESEP_BUILD_BENCHMARKS=ON
#   cmake --build build --target storesep_bench
#   build/benchmarks/storesep_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)

# Every *_bench.cpp here is one hot path (rk4_step_bench.cpp: one RK4 step, library vs hand
# written; trajectory_bench.cpp: a whole trajectory per integrator and controller; aero_*:
# the aero models), so adding a benchmark file needs no CMake edit. main.cpp runs the start-up
# checks and registers the benchmarks whose names are built at run time.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# The timed binary is built on request (`cmake --build build --target storesep_bench`,
# scripts/bench_compare.sh), not by the default build: nothing in the test suite runs it, and at
# -O3 it cost 110 CPU-s of CI's 20-minute budget. The default build (scripts/test.sh, CI) builds
# storesep_bench_check instead: the same sources compiled unoptimised and linked, never run, so a
# benchmark that no longer compiles or links still fails the build (measured: about half the
# compile time of -O3).
add_executable(storesep_bench EXCLUDE_FROM_ALL main.cpp ${bench_sources})
target_link_libraries(storesep_bench PRIVATE benchmark::benchmark storesep::compiled storesep_warnings)
add_executable(storesep_bench_check main.cpp ${bench_sources})
target_link_libraries(storesep_bench_check PRIVATE benchmark::benchmark storesep::compiled storesep_warnings)
target_compile_options(storesep_bench_check PRIVATE -O0)
# One unity unit: the check only proves the files compile and link, and compiling them together
# parses the benchmark and storesep headers once (measured: see the commit).
set_target_properties(storesep_bench_check PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# Timings need an optimised build: the build type's flags (Release: -O3 -DNDEBUG) are used;
# without a build type there would be none, so -O2 is added then.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  message(STATUS "storesep_bench: no CMAKE_BUILD_TYPE, compiling the benchmarks with -O2")
  target_compile_options(storesep_bench PRIVATE -O2)
endif()

# For the build machine's instruction set, configure the whole project with -DSTORESEP_NATIVE=ON
# (top-level CMakeLists.txt; STORESEP_BENCH_NATIVE is its alias): the kernels being timed live in
# storesep_compiled, so compiling this binary alone natively would not change them.
