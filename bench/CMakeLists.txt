# Benchmarks measure; tests never assert on wall time.
# dem_reference: the peers' reference bed (../shared/bench), one line per measurement.
add_executable(dem_reference dem_reference.cpp)
target_link_libraries(dem_reference PRIVATE hotbed_engine)
