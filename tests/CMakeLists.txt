find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer, so a layer's tests build without the layers after it.
set(LUMIS_TEST_LAYERS math sampling samplers bsdfs lights geometry scene render image apps)
foreach(layer ${LUMIS_TEST_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${layer}/*_test.cpp)
  if(layer_sources)
    add_executable(test_${layer} ${layer_sources})
    target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(test_${layer} PRIVATE lumis GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${layer} PRIVATE
      LUMIS_CLI_PATH="$<TARGET_FILE:lumis_cli>"
      LUMIS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
    add_dependencies(test_${layer} lumis_cli)
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# The allocation counter (apps/lumis/allocation_counter.cpp) replaces the global operator new of
# the executable that links it. test_apps otherwise runs the CLI as a child process and links no
# apps/ sources, so it compiles that one file itself to test it in-process; its other tests then
# run on the replaced operator new too, which only forwards to malloc and free.
target_sources(test_apps PRIVATE ${CMAKE_SOURCE_DIR}/apps/lumis/allocation_counter.cpp)
target_include_directories(test_apps PRIVATE ${CMAKE_SOURCE_DIR}/apps/lumis)
