# One executable per test file; the folder is the CTest label (unit, physics, service,
# reliability, slow).
# A file named <module>_<what>.cpp links only hotbed_<module> (so a module's tests build
# without the rest); any other name links the whole engine. proto_<what>.cpp also links
# hotbed_grpc; server_<what>.cpp links hotbed_server_core.
find_package(GTest REQUIRED)
foreach(tier unit physics service reliability slow)
  file(GLOB tier_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/*.cpp)
  foreach(source ${tier_sources})
    get_filename_component(stem ${source} NAME_WE)
    string(REGEX REPLACE "_.*" "" module ${stem})
    set(target ${tier}_${stem})
    add_executable(${target} ${source})
    if(TARGET hotbed_${module})
      target_link_libraries(${target} PRIVATE hotbed_${module})
    elseif(module STREQUAL "server")  # server_*.cpp: the job store and queue, no engine
      target_link_libraries(${target} PRIVATE hotbed_server_core)
    else()
      target_link_libraries(${target} PRIVATE hotbed_engine)
    endif()
    if(module STREQUAL "proto")  # proto_*.cpp check the service protos and their gRPC stubs
      target_link_libraries(${target} PRIVATE hotbed_grpc)
    endif()
    if(stem MATCHES "^server_service")  # server_service*.cpp: the gRPC service in-process
      target_link_libraries(${target} PRIVATE hotbed_server_service)
    endif()
    if(stem MATCHES "^server_service_with_workers")  # the service with real workers
      target_link_libraries(${target} PRIVATE hotbed_server_worker)
    endif()
    if(stem MATCHES "^server_events_")  # server_events_*.cpp: proto ↔ engine statistics
      target_link_libraries(${target} PRIVATE hotbed_server_events)
    endif()
    if(stem MATCHES "^server_worker_")  # server_worker_*.cpp: the worker pool, with the engine
      target_link_libraries(${target} PRIVATE hotbed_server_worker)
    endif()
    if(stem MATCHES "^server_dashboard_")  # server_dashboard_*.cpp: the HTTP side
      target_link_libraries(${target} PRIVATE hotbed_server_dashboard)
    endif()
    if(stem MATCHES "^server_executor_")  # server_executor_*.cpp: executors and Slurm commands
      target_link_libraries(${target} PRIVATE hotbed_server_executor)
    endif()
    target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(${target} PRIVATE HOTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME ${tier}.${stem} COMMAND ${target})
    set_tests_properties(${tier}.${stem} PROPERTIES LABELS ${tier}
                         ENVIRONMENT "OMP_NUM_THREADS=2")
  endforeach()
endforeach()

# The CLI end to end, read back with h5py (Debian's python3-h5py, hence /usr/bin/python3).
add_test(NAME unit.cli_hotbed_run
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_hotbed_run.py
                 $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR})
set_tests_properties(unit.cli_hotbed_run PROPERTIES LABELS unit)

# hotbed-server as a process, crashed and drained mid-run, with the CLI as client.
add_test(NAME service.server_process
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/service/test_server_process.py
                 $<TARGET_FILE:hotbed-server> $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR})
set_tests_properties(service.server_process PROPERTIES LABELS service TIMEOUT 600)

# The ΔP–U curve of the reference bed (about 15 minutes on two cores): docs/validation.md §9.
add_test(NAME slow.umf_curve
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slow/umf_curve.py
                 $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/umf_curve)
set_tests_properties(slow.umf_curve PROPERTIES LABELS slow TIMEOUT 3600)

# The ΔP–U curve of the 3-D reference bed, 4000 spheres in a column 8 cells wide and 4 thick
# (about 25 minutes on one core): docs/validation.md §15.
add_test(NAME slow.umf_curve_3d
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slow/umf_curve.py
                 $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/umf_curve_3d
                 --case reference_bed_3d.json --segment 0.3
                 --rising 0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.5
                 --falling 0.45,0.4,0.35,0.3,0.25,0.2,0.15,0.1,0.05 --plateau-from 0.35
                 --tolerance 0.05)
set_tests_properties(slow.umf_curve_3d PROPERTIES LABELS slow TIMEOUT 3600)

# A bubble injected into a 3-D bed at minimum fluidization against Davidson–Harrison (about
# 17 minutes on one core): docs/validation.md §16.
add_test(NAME slow.bubble_rise
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slow/bubble_rise.py
                 $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bubble_rise)
set_tests_properties(slow.bubble_rise PROPERTIES LABELS slow TIMEOUT 3600)

# The defluidization forecast across a restart, on the demo bed made hot (about 3 minutes).
add_test(NAME slow.forecast_restart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slow/forecast_restart.py
                 $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/forecast_restart)
set_tests_properties(slow.forecast_restart PROPERTIES LABELS slow TIMEOUT 1800)

# A shortened study on a reduced bed, settled once, then the report (a few minutes on two
# cores): docs/paper.md.
add_test(NAME slow.study_report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slow/study_report.py
                 $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/study_report)
set_tests_properties(slow.study_report PROPERTIES LABELS slow TIMEOUT 3600)

# The agglomeration trend with the inlet temperature on the reduced bed, four seeds, the first
# through hotbed-server and its stream (about 45 minutes on two cores): docs/validation.md §13.
if(TARGET hotbed_python_stubs)
  add_test(NAME slow.temperature_trend
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slow/temperature_trend.py
                   $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/temperature_trend
                   --server $<TARGET_FILE:hotbed-server>)
  set_tests_properties(slow.temperature_trend PROPERTIES
    LABELS slow TIMEOUT 5400
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/client/python:${HOTBED_PYTHON_DIR}")
endif()

# The settling bed uses both cores for a minute; beside other tests its OpenMP barriers wait
# for a descheduled thread at every step, so it runs alone.
set_tests_properties(physics.settling_bed_height PROPERTIES RUN_SERIAL TRUE)
# Likewise the fluidized reference bed (about two minutes on two threads).
set_tests_properties(physics.fluidized_bed_pressure_drop PROPERTIES RUN_SERIAL TRUE TIMEOUT 900)

# A Python test against the real binaries: its name, label, timeout, then the script and its
# arguments; the client package (source tree), tests/support and the generated stubs (build
# tree, hotbed_python_stubs, part of ALL) on PYTHONPATH.
function(hotbed_python_test name label timeout)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/client/python:${CMAKE_CURRENT_SOURCE_DIR}/support:${HOTBED_PYTHON_DIR}")
endfunction()

if(TARGET hotbed_python_stubs)
  set(server $<TARGET_FILE:hotbed-server>)
  set(cli $<TARGET_FILE:hotbed>)
  # The Python client package against a real server.
  hotbed_python_test(service.python_client service 300
                     ${CMAKE_CURRENT_SOURCE_DIR}/service/test_python_client.py ${server}
                     ${PROJECT_SOURCE_DIR})
  # Settle once, then fan out: sweep combinations from one settled bed against local runs.
  hotbed_python_test(service.settle_once_sweep service 600
                     ${CMAKE_CURRENT_SOURCE_DIR}/service/test_settle_once_sweep.py ${server} ${cli}
                     ${PROJECT_SOURCE_DIR})
  # --executor slurm against a real single-node Slurm cluster that the test starts (as root):
  # a sweep, live frames, cancel, the time-limit signal, kill -9 of a worker and of the server.
  hotbed_python_test(service.slurm_executor service 900
                     ${CMAKE_CURRENT_SOURCE_DIR}/service/test_slurm_executor.py ${server} ${cli}
                     ${PROJECT_SOURCE_DIR})
  # The dashboard (--http) in headless Chromium through Selenium: login, live curves, identity
  # isolation, the alarm banner, a sweep side by side, a resumed event stream.
  hotbed_python_test(service.dashboard service 600
                     ${CMAKE_CURRENT_SOURCE_DIR}/service/test_dashboard.py ${server}
                     ${PROJECT_SOURCE_DIR})
  # The reliability suite beyond the C++ tests (tests/reliability/): particle-file cases through
  # a real server from the CLI and the Python client; the data directory on a full disk (a
  # tmpfs mounted by the test, as root); kill -9 of the server at four moments of one job;
  # hundreds of malformed cases through validate, submit and a local run (about 30 s).
  hotbed_python_test(reliability.particle_file_jobs reliability 300
                     ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_particle_file_jobs.py ${server}
                     ${cli})
  hotbed_python_test(reliability.full_disk reliability 600
                     ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_full_disk.py ${server})
  hotbed_python_test(reliability.kill_server reliability 900
                     ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_kill_server.py ${server} ${cli}
                     ${PROJECT_SOURCE_DIR})
  hotbed_python_test(reliability.cli_error_codes reliability 120
                     ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_cli_error_codes.py ${cli})
  hotbed_python_test(reliability.identity_isolation reliability 300
                     ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_identity_isolation.py ${server})
  # The dashboard under 500 event streams, beyond its caps, with idle and dribbling
  # connections, and wrong tokens backing off (about a minute).
  hotbed_python_test(reliability.dashboard_under_load reliability 300
                     ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_dashboard_under_load.py ${server})
  hotbed_python_test(reliability.malformed_cases reliability 600
                     ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_malformed_cases.py ${server} ${cli})
endif()

# The Prometheus alerting rules (deploy/prometheus/) on a series recorded from a bed that
# defluidized.
add_test(NAME unit.prometheus_rules
         COMMAND promtool test rules ${PROJECT_SOURCE_DIR}/deploy/prometheus/hotbed-rules.test.yml
                 ${PROJECT_SOURCE_DIR}/deploy/prometheus/hotbed-forecast-rules.test.yml)
set_tests_properties(unit.prometheus_rules PROPERTIES LABELS unit TIMEOUT 60)

# The study's report (python3 -m hotbed.report) on small results files written here.
add_test(NAME unit.study_report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_study_report.py)
set_tests_properties(unit.study_report PROPERTIES
  LABELS unit TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/client/python")

# The pressure-signal detector (python3 -m hotbed.pressure_detector) on synthetic signals.
add_test(NAME unit.pressure_detector
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_pressure_detector.py)
set_tests_properties(unit.pressure_detector PROPERTIES
  LABELS unit TIMEOUT 60
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/client/python")

# The forecast's calibration replays the engine's forecast (cases/study/forecast_calibration.py).
add_test(NAME unit.forecast_calibration
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_forecast_calibration.py)
set_tests_properties(unit.forecast_calibration PROPERTIES
  LABELS unit TIMEOUT 60
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/client/python")

# The README's install lines for the Python package, run as written (a few seconds).
add_test(NAME unit.python_install_as_documented
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/python_install_as_documented.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(unit.python_install_as_documented PROPERTIES LABELS unit TIMEOUT 300)

# The per-ISA kernel objects export only their namespaced entry point (a leaked inline
# function with wide instructions would break the binary on older CPUs).
set(isa_objects "")
foreach(isa baseline avx2 avx512)
  if(TARGET hotbed_isa_kernels_${isa})
    list(APPEND isa_objects $<TARGET_OBJECTS:hotbed_isa_kernels_${isa}>)
  endif()
endforeach()
add_test(NAME unit.isa_objects_are_self_contained
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/isa_objects_are_self_contained.sh ${isa_objects})
set_tests_properties(unit.isa_objects_are_self_contained PROPERTIES LABELS unit)
