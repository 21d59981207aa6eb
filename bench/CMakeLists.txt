# Benchmarks measure; tests never assert on wall time.
# dem_reference: the peers' reference bed (../shared/bench), one line per measurement.
add_executable(dem_reference dem_reference.cpp)
target_link_libraries(dem_reference PRIVATE hotbed_engine)
# memory_bandwidth: the STREAM triad, for the bandwidth bound of docs/performance.md.
add_executable(memory_bandwidth memory_bandwidth.cpp)
target_link_libraries(memory_bandwidth PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(memory_bandwidth PRIVATE -O3)
