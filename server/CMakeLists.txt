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
target_link_libraries(hotbed_server_core PUBLIC hotbed_core SQLiteCpp)
