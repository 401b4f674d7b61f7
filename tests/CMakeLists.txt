find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per subsystem folder under tests/ (tests/<module>/*.cpp).
file(GLOB TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${TEST_DIRS})
  get_filename_component(module ${dir} NAME)
  if(RAILNOISE_ONLY_MODULES AND NOT module IN_LIST RAILNOISE_ONLY_MODULES)
    continue()
  endif()
  if(IS_DIRECTORY ${dir})
    file(GLOB module_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(module_sources)
      add_executable(test_${module} ${module_sources})
      target_link_libraries(test_${module} PRIVATE railnoise_lib GTest::gtest GTest::gtest_main)
      if(TARGET railnoise)
        target_compile_definitions(test_${module} PRIVATE RAILNOISE_BINARY="$<TARGET_FILE:railnoise>")
        add_dependencies(test_${module} railnoise)
      endif()
      gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES TIMEOUT 600)
    endif()
  endif()
endforeach()

# Source rules (the layering of src/railnoise/LAYERS, short functions), each with a self-test
# that shows a violation is caught.
set(RULES ${CMAKE_CURRENT_SOURCE_DIR}/source_rules)
add_test(NAME source_rules.layering COMMAND ${Python3_EXECUTABLE} ${RULES}/check_layers.py ${PROJECT_SOURCE_DIR}/src)
add_test(NAME source_rules.layering_self_test COMMAND ${Python3_EXECUTABLE} ${RULES}/check_layers.py --self-test)
add_test(NAME source_rules.function_length_src
         COMMAND ${Python3_EXECUTABLE} ${RULES}/check_function_length.py ${PROJECT_SOURCE_DIR}/src 80)
add_test(NAME source_rules.function_length_apps
         COMMAND ${Python3_EXECUTABLE} ${RULES}/check_function_length.py ${PROJECT_SOURCE_DIR}/apps 80)
add_test(NAME source_rules.function_length_self_test
         COMMAND ${Python3_EXECUTABLE} ${RULES}/check_function_length.py --self-test)

# report.html in a real browser (headless Chromium from scripts/install-deps.sh): every bundled
# case and every other kind of results folder; exit 77 (skipped) where no Chromium is installed.
if(TARGET railnoise)
  add_test(NAME report.browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.py
                   --railnoise $<TARGET_FILE:railnoise>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
