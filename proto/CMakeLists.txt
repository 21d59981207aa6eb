# Generated C++ for the case schema. Only src/hotbed/case/ (and the service) reads it.
file(GLOB HOTBED_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hotbed/v1/*.proto)
if(HOTBED_PROTOS)
  add_library(hotbed_proto STATIC ${HOTBED_PROTOS})
  target_link_libraries(hotbed_proto PUBLIC protobuf::libprotobuf)
  target_include_directories(hotbed_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  protobuf_generate(TARGET hotbed_proto LANGUAGE cpp
                    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
endif()
