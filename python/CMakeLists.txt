# The Python package: build/python/railnoise/ (the _railnoise extension next to the pure-Python
# package files). Use it with PYTHONPATH=build/python.
find_package(pybind11 2.10 CONFIG REQUIRED)
set(RAILNOISE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/railnoise)
# The interpreter the package is for (make prints it with the PYTHONPATH to use).
file(WRITE ${CMAKE_BINARY_DIR}/python/interpreter "${Python3_EXECUTABLE}")
pybind11_add_module(_railnoise MODULE src/module.cpp)
target_link_libraries(_railnoise PRIVATE railnoise_lib)
set_target_properties(_railnoise PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RAILNOISE_PYTHON_DIR})
file(GLOB RAILNOISE_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/railnoise/*.py)
foreach(f ${RAILNOISE_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(TARGET _railnoise POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${RAILNOISE_PYTHON_DIR}/${name})
endforeach()
add_custom_command(TARGET _railnoise POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E echo "railnoise Python package: PYTHONPATH=${CMAKE_BINARY_DIR}/python ${Python3_EXECUTABLE}")

if(RAILNOISE_BUILD_TESTS)
  # The pytest suite (python/tests) and the examples (examples/python, run by the suite).
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MPLBACKEND=Agg"
                       TIMEOUT 900)
endif()
