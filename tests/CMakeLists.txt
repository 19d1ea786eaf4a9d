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
