# The engine: one static library per concept folder (DESIGN.md §1), linked in layers so that a
# folder can only use what sits below it. hotbed_engine is all of them.

# hotbed_module(NAME DEPS ...): builds src/hotbed/NAME/*.cpp into hotbed_NAME.
function(hotbed_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(hotbed_${name} STATIC ${sources})
    target_link_libraries(hotbed_${name} PUBLIC ${M_DEPS})
  else()
    add_library(hotbed_${name} INTERFACE)
    target_link_libraries(hotbed_${name} INTERFACE ${M_DEPS})
  endif()
endfunction()

add_library(hotbed_base INTERFACE)
target_include_directories(hotbed_base INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(hotbed_base INTERFACE HOTBED_VERSION="${PROJECT_VERSION}")
target_link_libraries(hotbed_base INTERFACE Eigen3::Eigen)
if(HOTBED_OPENMP)
  target_link_libraries(hotbed_base INTERFACE OpenMP::OpenMP_CXX)
endif()

# The contact law's sub-model headers (contact/*.h but pair_history) are header-only and read only
# core and the plain structs of params/case_params.h, so params::validate asks them for the
# collision time without a link dependency on hotbed_contact.
hotbed_module(core DEPS hotbed_base)
hotbed_module(params DEPS hotbed_core)
hotbed_module(particles DEPS hotbed_params)
hotbed_module(neighbor DEPS hotbed_particles)
hotbed_module(contact DEPS hotbed_params hotbed_particles hotbed_neighbor)
hotbed_module(bridges DEPS hotbed_params)
hotbed_module(bodies DEPS hotbed_particles)
hotbed_module(gas DEPS hotbed_params Eigen3::Eigen)
hotbed_module(io DEPS hotbed_particles hotbed_bodies hotbed_gas hdf5::hdf5_cpp hdf5::hdf5)
if(TARGET hotbed_proto)
  hotbed_module(case DEPS hotbed_params hotbed_proto)
endif()
hotbed_module(coupling DEPS hotbed_gas hotbed_particles hotbed_bodies)
hotbed_module(energy DEPS hotbed_gas hotbed_coupling hotbed_particles)
hotbed_module(stats DEPS hotbed_particles hotbed_contact hotbed_bodies hotbed_gas)
hotbed_module(sim DEPS hotbed_io hotbed_stats hotbed_gas hotbed_coupling hotbed_bridges hotbed_energy hotbed_params hotbed_particles hotbed_neighbor hotbed_contact
                       hotbed_bodies hotbed_io spdlog::spdlog)

# The cost model's calibration bed (sim/cost_model.h), embedded in the engine.
set(calibration_bed_csv ${PROJECT_SOURCE_DIR}/cases/calibration/packed_2000.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${calibration_bed_csv})
file(READ ${calibration_bed_csv} calibration_bed)
configure_file(sim/calibration_bed.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/calibration_bed.cpp @ONLY)
target_sources(hotbed_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/calibration_bed.cpp)

# The vector kernels (sim/isa.h: the batched contacts of sim/pair_batch.h, the plate walls of
# sim/plate_walls.h), built once per instruction set and chosen at run time: the same binary
# runs on any x86-64 and uses AVX2 or AVX-512 where the CPU has them.
# HOTBED_ISA forces one (a CPU without it then cannot run the binary).
set(HOTBED_ISA "auto" CACHE STRING "Batched contact kernel: auto, baseline, avx2 or avx512")
set_property(CACHE HOTBED_ISA PROPERTY STRINGS auto baseline avx2 avx512)
if(NOT HOTBED_ISA MATCHES "^(auto|baseline|avx2|avx512)$")
  message(FATAL_ERROR "HOTBED_ISA must be auto, baseline, avx2 or avx512, got ${HOTBED_ISA}")
endif()
set(hotbed_isas baseline)
set(hotbed_isa_flags_baseline "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  list(APPEND hotbed_isas avx2 avx512)
  set(hotbed_isa_flags_avx2 -march=x86-64-v3)
  set(hotbed_isa_flags_avx512 -march=x86-64-v4 -mprefer-vector-width=512)
endif()
foreach(isa ${hotbed_isas})
  add_library(hotbed_isa_kernels_${isa} OBJECT sim/isa/pair_batch_kernel.cpp
                                               sim/isa/plate_wall_kernel.cpp
                                               sim/isa/sphere_pass_kernel.cpp)
  target_link_libraries(hotbed_isa_kernels_${isa} PRIVATE hotbed_base)
  target_compile_definitions(hotbed_isa_kernels_${isa} PRIVATE HOTBED_ISA_NAMESPACE=${isa})
  target_compile_options(hotbed_isa_kernels_${isa} PRIVATE ${hotbed_isa_flags_${isa}}
                         -fno-math-errno -fno-trapping-math)
  target_sources(hotbed_sim PRIVATE $<TARGET_OBJECTS:hotbed_isa_kernels_${isa}>)
  string(TOUPPER ${isa} isa_upper)
  target_compile_definitions(hotbed_sim PRIVATE HOTBED_HAVE_${isa_upper})
endforeach()
target_compile_definitions(hotbed_sim PRIVATE HOTBED_FORCED_ISA="${HOTBED_ISA}")

add_library(hotbed_engine INTERFACE)
target_link_libraries(hotbed_engine INTERFACE hotbed_sim)
if(TARGET hotbed_case)
  target_link_libraries(hotbed_engine INTERFACE hotbed_case)
endif()
