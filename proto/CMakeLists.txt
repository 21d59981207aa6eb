# Generated C++ for the protos. hotbed_proto (protobuf only) holds every message: the case schema
# that src/hotbed/case/ reads, the service's messages and google.rpc's error details; the engine
# links it and stays free of gRPC. hotbed_grpc adds the gRPC stubs of the service for the server
# and the clients. Headers are included by proto path: "hotbed/v1/service.grpc.pb.h",
# "google/rpc/error_details.pb.h".
file(GLOB HOTBED_PROTOS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/hotbed/v1/*.proto
     ${CMAKE_CURRENT_SOURCE_DIR}/google/rpc/*.proto)
if(HOTBED_PROTOS)
  add_library(hotbed_proto STATIC ${HOTBED_PROTOS})
  target_link_libraries(hotbed_proto PUBLIC protobuf::libprotobuf)
  target_include_directories(hotbed_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  protobuf_generate(TARGET hotbed_proto LANGUAGE cpp
                    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${Protobuf_INCLUDE_DIRS}
                    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
endif()

# Services: the gRPC stubs of each proto that declares one.
set(HOTBED_SERVICE_PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/hotbed/v1/service.proto
                          ${CMAKE_CURRENT_SOURCE_DIR}/hotbed/v1/worker.proto)
if(TARGET hotbed_proto)
  add_library(hotbed_grpc STATIC ${HOTBED_SERVICE_PROTOS})
  target_link_libraries(hotbed_grpc PUBLIC hotbed_proto gRPC::grpc++)
  protobuf_generate(TARGET hotbed_grpc LANGUAGE grpc
                    GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                    PLUGIN protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
                    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${Protobuf_INCLUDE_DIRS}
                    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
endif()
