# The hotbed command-line client: `hotbed run` drives the engine locally; the other commands
# talk to hotbed-server over gRPC.
file(GLOB HOTBED_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hotbed ${HOTBED_CLI_SOURCES})
target_link_libraries(hotbed PRIVATE hotbed_engine hotbed_grpc hotbed_server_core CLI11::CLI11)
