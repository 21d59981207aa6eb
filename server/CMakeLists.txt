# hotbed-server in parts (STYLE.md §5). hotbed_server_core: the job store and the queue, plain
# C++ over SQLite, without gRPC, so their tests build and run without the service.
find_package(SQLiteCpp REQUIRED)

file(GLOB server_core_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/store/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/queue/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/stream/*.cpp)
add_library(hotbed_server_core STATIC ${server_core_sources})
# Headers are included as "server/store/job_store.h".
target_include_directories(hotbed_server_core PUBLIC ${PROJECT_SOURCE_DIR})
# SQLiteCpp's imported target brings SQLite::SQLite3, Threads and dl with it. Public so that
# tests can inspect the database file directly.
target_link_libraries(hotbed_server_core PUBLIC hotbed_core SQLiteCpp spdlog::spdlog)

# hotbed_server_events: job states and StateChange events as service.proto spells them, shared
# by the workers and the service.
file(GLOB server_events_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/events/*.cpp)
add_library(hotbed_server_events STATIC ${server_events_sources})
target_link_libraries(hotbed_server_events PUBLIC hotbed_server_core hotbed_proto hotbed_stats)

# hotbed_server_worker: the worker pool that runs jobs with the engine (no gRPC).
file(GLOB server_worker_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/worker/*.cpp)
add_library(hotbed_server_worker STATIC ${server_worker_sources})
target_link_libraries(hotbed_server_worker PUBLIC hotbed_server_events hotbed_engine)

# hotbed_server_service: the gRPC layer (callback API) over the store and the hub; no workers.
file(GLOB server_service_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/service/*.cpp)
add_library(hotbed_server_service STATIC ${server_service_sources})
target_link_libraries(hotbed_server_service PUBLIC hotbed_server_events hotbed_grpc hotbed_engine
                      gRPC::grpc++ gRPC::grpc++_reflection spdlog::spdlog CLI11::CLI11)

# hotbed_server_executor: where jobs run, in this process (the worker pool) or on Slurm.
file(GLOB server_executor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/executor/*.cpp)
add_library(hotbed_server_executor STATIC ${server_executor_sources})
target_link_libraries(hotbed_server_executor PUBLIC hotbed_server_worker spdlog::spdlog)

# hotbed_server_metrics: Prometheus metrics (prometheus-cpp) and the gRPC interceptor that counts.
find_package(prometheus-cpp CONFIG REQUIRED)
file(GLOB server_metrics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp)
add_library(hotbed_server_metrics STATIC ${server_metrics_sources})
target_link_libraries(hotbed_server_metrics PUBLIC hotbed_server_events prometheus-cpp::core
                      gRPC::grpc++)

# hotbed_server_dashboard: the HTTP listener (an epoll loop of its own, dashboard/http_listener.h),
# its page and the vendored uPlot compiled in (dashboard/embed_web_assets.cmake), and /metrics.
file(GLOB_RECURSE dashboard_web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/web/*)
set(dashboard_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/dashboard/web_assets.cpp)
add_custom_command(
  OUTPUT ${dashboard_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/dashboard/web
          -DOUT=${dashboard_assets_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/embed_web_assets.cmake
  DEPENDS ${dashboard_web_files} ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/embed_web_assets.cmake
  COMMENT "Embedding the dashboard's web files")
file(GLOB server_dashboard_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/*.cpp)
add_library(hotbed_server_dashboard STATIC ${server_dashboard_sources} ${dashboard_assets_cpp})
target_link_libraries(hotbed_server_dashboard PUBLIC hotbed_server_service hotbed_server_metrics)

# hotbed-server: the service, health checking, reflection and the executors.
add_executable(hotbed-server ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(hotbed-server PRIVATE hotbed_server_service)
target_link_libraries(hotbed-server PRIVATE hotbed_server_executor hotbed_server_dashboard)
install(TARGETS hotbed-server RUNTIME DESTINATION bin)

# hotbed-worker: one attempt of a job on a cluster node, reporting to hotbed-server.
file(GLOB server_node_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/*.cpp)
add_executable(hotbed-worker ${server_node_sources})
target_link_libraries(hotbed-worker PRIVATE hotbed_server_worker hotbed_grpc gRPC::grpc++
                      CLI11::CLI11)
install(TARGETS hotbed-worker RUNTIME DESTINATION bin)
