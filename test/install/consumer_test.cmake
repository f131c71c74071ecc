# ctest driver (CMakeLists.txt, test "install_consumer"): installs the build tree BUILD_DIR into
# BUILD_DIR/install_test, then configures, builds and runs test/install/consumer against it with
# find_package(trench_finder). Fails on the first step that fails, with its output.
foreach(v BUILD_DIR SOURCE_DIR GENERATOR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer_test.cmake: -D${v}=... is required")
  endif()
endforeach()
set(prefix "${BUILD_DIR}/install_test")
set(consumer_build "${BUILD_DIR}/install_test_consumer")
file(REMOVE_RECURSE "${prefix}" "${consumer_build}")

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install_consumer: ${name} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "install_consumer: ${name}: ok\n${out}")
endfunction()

step("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/lib/cmake/trench_finder/trench_finderConfig.cmake")
  message(FATAL_ERROR "install_consumer: no trench_finderConfig.cmake under ${prefix}/lib/cmake")
endif()
if(EXISTS "${prefix}/include/trench_finder/sim" OR EXISTS "${prefix}/include/trench_finder/ros")
  message(FATAL_ERROR "install_consumer: simulator or ROS headers were installed with the core")
endif()
step("configure" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/test/install/consumer" -B "${consumer_build}"
     -G "${GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
step("build" "${CMAKE_COMMAND}" --build "${consumer_build}")
step("run" "${consumer_build}/consumer")
