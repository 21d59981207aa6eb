# The hotbed command-line client: `hotbed run` drives the engine locally; the other commands
# talk to hotbed-server over gRPC.
file(GLOB HOTBED_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hotbed ${HOTBED_CLI_SOURCES})
target_link_libraries(hotbed PRIVATE hotbed_engine hotbed_grpc hotbed_server_events CLI11::CLI11)

# The Python package's protobuf and gRPC modules (client/python/generate_stubs.py), generated
# into BUILD/python/hotbed/_generated at build time and never into the source tree. Use the
# package from a checkout with PYTHONPATH=client/python:BUILD/python.
find_program(HOTBED_GRPC_PYTHON_PLUGIN grpc_python_plugin)
set(HOTBED_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "generated Python modules")
if(HOTBED_GRPC_PYTHON_PLUGIN)
  set(stub_protos
      ${PROJECT_SOURCE_DIR}/proto/hotbed/v1/case.proto
      ${PROJECT_SOURCE_DIR}/proto/hotbed/v1/service.proto
      ${PROJECT_SOURCE_DIR}/proto/google/rpc/status.proto
      ${PROJECT_SOURCE_DIR}/proto/google/rpc/error_details.proto)
  set(stub_root ${HOTBED_PYTHON_DIR}/hotbed/_generated)
  set(stub_outputs
      ${stub_root}/hotbed/v1/case_pb2.py
      ${stub_root}/hotbed/v1/service_pb2.py
      ${stub_root}/hotbed/v1/service_pb2_grpc.py
      ${stub_root}/google/rpc/status_pb2.py
      ${stub_root}/google/rpc/error_details_pb2.py)
  add_custom_command(
    OUTPUT ${stub_outputs}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/generate_stubs.py
            ${HOTBED_PYTHON_DIR} --proto-dir ${PROJECT_SOURCE_DIR}/proto
            --protoc ${Protobuf_PROTOC_EXECUTABLE} --plugin ${HOTBED_GRPC_PYTHON_PLUGIN}
    DEPENDS ${stub_protos} ${CMAKE_CURRENT_SOURCE_DIR}/python/generate_stubs.py
            ${CMAKE_CURRENT_SOURCE_DIR}/python/hotbed/_generated/__init__.py
    COMMENT "Generating the Python stubs of the hotbed protos"
    VERBATIM)
  add_custom_target(hotbed_python_stubs ALL DEPENDS ${stub_outputs})
else()
  message(STATUS "grpc_python_plugin not found: no Python stubs (apt-get install "
                 "protobuf-compiler-grpc), no service.python_client test")
endif()
install(TARGETS hotbed RUNTIME DESTINATION bin)
