# libFuzzer targets (-DLUMIS_FUZZ=ON, clang only, in a build directory of their own: `make fuzz`).
# Each compiles just the sources it fuzzes, instrumented, so the fuzz build needs none of the
# layers' libraries (nor Embree, TBB, ...) built with clang.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LUMIS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(LUMIS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                     -fno-omit-frame-pointer -g)

function(lumis_add_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${LUMIS_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${LUMIS_FUZZ_FLAGS})
endfunction()

set(src ${PROJECT_SOURCE_DIR}/src/lumis)
lumis_add_fuzzer(pbrt_parser_fuzz ${src}/scene/pbrt/parser.cpp ${src}/scene/pbrt/tokenizer.cpp
                 ${src}/scene/pbrt/params.cpp)
lumis_add_fuzzer(ply_reader_fuzz ${src}/geometry/ply_reader.cpp)
target_link_libraries(ply_reader_fuzz PRIVATE ZLIB::ZLIB)
