# Benchmarks measure; tests never assert on wall time.
# dem_reference: the peers' reference bed (../shared/bench), one line per measurement.
add_executable(dem_reference dem_reference.cpp)
target_link_libraries(dem_reference PRIVATE hotbed_engine)
# memory_bandwidth: the STREAM triad, for the bandwidth bound of docs/performance.md.
add_executable(memory_bandwidth memory_bandwidth.cpp)
target_link_libraries(memory_bandwidth PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(memory_bandwidth PRIVATE -O3)
# gas_step_3d: one CFD step of the gas and its energy, as the engine takes it, on grids of
# growing size (docs/performance.md).
add_executable(gas_step_3d gas_step_3d.cpp)
target_link_libraries(gas_step_3d PRIVATE hotbed_energy)
target_compile_options(gas_step_3d PRIVATE -O3)
# pressure_solver_3d: the pressure-correction equation on 3-D grids, factorised and iterative;
# with hypre's BoomerAMG where libhypre-dev and MPI are installed (docs/performance.md). Not part
# of the default build: `make -C build pressure_solver_3d`.
add_executable(pressure_solver_3d EXCLUDE_FROM_ALL pressure_solver_3d.cpp)
target_link_libraries(pressure_solver_3d PRIVATE Eigen3::Eigen)
target_compile_options(pressure_solver_3d PRIVATE -O3)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY HYPRE)
find_package(MPI COMPONENTS C CXX QUIET)
if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY AND MPI_C_FOUND AND MPI_CXX_FOUND)
  target_compile_definitions(pressure_solver_3d PRIVATE HOTBED_BENCH_HYPRE)
  target_include_directories(pressure_solver_3d PRIVATE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(pressure_solver_3d PRIVATE ${HYPRE_LIBRARY} MPI::MPI_C MPI::MPI_CXX)
endif()
