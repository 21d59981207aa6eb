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

add_library(hotbed_engine INTERFACE)
target_link_libraries(hotbed_engine INTERFACE hotbed_sim)
if(TARGET hotbed_case)
  target_link_libraries(hotbed_engine INTERFACE hotbed_case)
endif()
