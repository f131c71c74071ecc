cmake_minimum_required(VERSION 3.16)
project(trench_finder VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Options
#   TRENCH_FINDER_BUILD_ROS        build the catkin package (needs catkin/roscpp)
#   TRENCH_FINDER_CORE_ONLY        build only the ROS-free core and its tests
#                                  (Eigen + the standard library): the firmware build
#   TRENCH_FINDER_NO_EXCEPTIONS    build with -fno-exceptions -fno-rtti (implies CORE_ONLY)
#   TRENCH_FINDER_BUILD_TESTS      GoogleTest suites
#   TRENCH_FINDER_BUILD_BENCHMARKS Google Benchmark programs (when found)
#   TRENCH_FINDER_SANITIZE         "address;undefined" or "thread" etc.
#   TRENCH_FINDER_WERROR           warnings are errors (-Werror; scripts/test.sh, CI)
# ---------------------------------------------------------------------------
option(TRENCH_FINDER_BUILD_ROS "Build the ROS 1 (catkin) layer" ON)
option(TRENCH_FINDER_CORE_ONLY "Build only the ROS-free core" OFF)
option(TRENCH_FINDER_NO_EXCEPTIONS "Build with -fno-exceptions -fno-rtti (core only)" OFF)
option(TRENCH_FINDER_BUILD_TESTS "Build the tests" ON)
option(TRENCH_FINDER_BUILD_BENCHMARKS "Build the benchmarks" ON)
set(TRENCH_FINDER_SANITIZE "" CACHE STRING "Sanitizers, e.g. address;undefined")
option(TRENCH_FINDER_WERROR "Treat compiler warnings as errors (CI)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(TRENCH_FINDER_NO_EXCEPTIONS)
  set(TRENCH_FINDER_CORE_ONLY ON)
  add_compile_options(-fno-exceptions -fno-rtti)
endif()
if(TRENCH_FINDER_CORE_ONLY)
  set(TRENCH_FINDER_BUILD_ROS OFF)
endif()

set(TF_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2)
if(TRENCH_FINDER_WERROR)
  list(APPEND TF_WARNINGS -Werror)
  if(TRENCH_FINDER_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> (std::function in
    # _NFA::_M_insert_*) once the sanitizers' instrumentation is on (the asan+ubsan build at
    # -O1, test/eval/batch_runner_test.cc). A warning there, not an error; every other
    # warning stays an error, and the default and firmware builds keep the check whole.
    list(APPEND TF_WARNINGS -Wno-error=maybe-uninitialized)
  endif()
endif()

if(TRENCH_FINDER_SANITIZE)
  string(REPLACE ";" "," _tf_san "${TRENCH_FINDER_SANITIZE}")
  add_compile_options(-fsanitize=${_tf_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_tf_san})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# catkin is optional: without it (or with CORE_ONLY) this is a plain CMake project.
set(TF_WITH_CATKIN OFF)
# The ROS layer builds inside a catkin workspace (scripts/build_ros.sh makes one under
# build/ros_ws); a plain `cmake -S . -B build` is the ROS-free library, simulator and runner.
if(TRENCH_FINDER_BUILD_ROS AND DEFINED CATKIN_DEVEL_PREFIX)
  set(TF_WITH_CATKIN ON)
elseif(TRENCH_FINDER_BUILD_ROS)
  message(STATUS "trench_finder: not in a catkin workspace, building without the ROS layer")
endif()

set(TF_ROS_COMPONENTS roscpp rospy std_msgs geometry_msgs sensor_msgs nav_msgs
    visualization_msgs rosgraph_msgs tf2_ros)
if(TF_WITH_CATKIN)
  find_package(catkin REQUIRED COMPONENTS ${TF_ROS_COMPONENTS} message_generation)
  # msg/ holds the service too (the package layout has no srv/ folder).
  add_message_files(DIRECTORY msg FILES
    BehaviorCommand.msg BehaviorState.msg FeatureDetection.msg SensedDepth.msg SimStatus.msg)
  add_service_files(DIRECTORY msg FILES GetBehaviorMaps.srv)
  generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES trench_finder_core trench_finder_config
    CATKIN_DEPENDS message_runtime ${TF_ROS_COMPONENTS}
    DEPENDS EIGEN3)
endif()

# ---------------------------------------------------------------------------
# Core: Eigen and the standard library only.
# ---------------------------------------------------------------------------
# The baselines the paper compares trench_finder with (src/core/baselines: reactive, SCLC, the
# lawnmower survey, the follow-and-turn they share) are their own target, an object library:
# they use the core's parts (patterns, MapRecorder, PatternDriver) and only the behavior stack
# (behavior_stack.h, which builds the behavior config.adaptive.kind names) uses them, so the one
# library users link, trench_finder_core, carries their objects. No other core file includes
# them (ctest core_decision_code_excludes_baselines).
file(GLOB TF_BASELINE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/baselines/*.cc)
add_library(trench_finder_baselines OBJECT ${TF_BASELINE_SOURCES})
target_include_directories(trench_finder_baselines PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(trench_finder_baselines PUBLIC Eigen3::Eigen)
target_compile_options(trench_finder_baselines PRIVATE ${TF_WARNINGS})
set_target_properties(trench_finder_baselines PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB TF_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.cc)
add_library(trench_finder_core ${TF_CORE_SOURCES} $<TARGET_OBJECTS:trench_finder_baselines>)
target_include_directories(trench_finder_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(trench_finder_core PUBLIC Eigen3::Eigen)
target_compile_options(trench_finder_core PRIVATE ${TF_WARNINGS})
set_target_properties(trench_finder_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
add_library(trench_finder::core ALIAS trench_finder_core)  # as the installed package names it

# ---------------------------------------------------------------------------
# Config loader (yaml-cpp): outside the core.
# ---------------------------------------------------------------------------
if(NOT TRENCH_FINDER_CORE_ONLY)
  find_package(yaml-cpp REQUIRED)
  file(GLOB TF_CONFIG_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/config/*.cc)
  add_library(trench_finder_config ${TF_CONFIG_SOURCES})
  target_include_directories(trench_finder_config PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(trench_finder_config PUBLIC trench_finder_core yaml-cpp)
  target_compile_options(trench_finder_config PRIVATE ${TF_WARNINGS})
  target_compile_definitions(trench_finder_config PUBLIC
    $<BUILD_INTERFACE:TRENCH_FINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}">)
  set_target_properties(trench_finder_config PROPERTIES POSITION_INDEPENDENT_CODE ON
    EXPORT_NAME config)
  add_library(trench_finder::config ALIAS trench_finder_config)
  # docs/CONFIG.md's key tables are generated from the declarations (config_loader.cc):
  # `trench_finder_config_doc docs/CONFIG.md` rewrites them; the test config_doc_up_to_date
  # fails when the file differs.
  add_executable(trench_finder_config_doc nodes/config_doc_main.cc)
  target_link_libraries(trench_finder_config_doc PRIVATE trench_finder_config)
  target_compile_options(trench_finder_config_doc PRIVATE ${TF_WARNINGS})
endif()

# ---------------------------------------------------------------------------
# Simulator (GDAL for the bathymetry rasters, yaml-cpp for sidecars) and the
# headless mission runner (OpenCV for its figures): outside the core, no ROS.
# ---------------------------------------------------------------------------
if(NOT TRENCH_FINDER_CORE_ONLY)
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
  if(OpenCV_FOUND)
    set(TF_OPENCV_LIBS ${OpenCV_LIBS})
    set(TF_OPENCV_INCLUDE ${OpenCV_INCLUDE_DIRS})
  else()
    # Debian's light OpenCV packages ship no OpenCVConfig.cmake: look the parts up by hand.
    find_path(TF_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
    foreach(m core imgproc imgcodecs)
      find_library(TF_OPENCV_${m} opencv_${m} REQUIRED)
      list(APPEND TF_OPENCV_LIBS ${TF_OPENCV_${m}})
    endforeach()
  endif()

  find_package(GDAL REQUIRED)  # Debian: libgdal-dev (scripts/install_deps.sh)

  file(GLOB TF_SIM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sim/*.cc)
  add_library(trench_finder_sim ${TF_SIM_SOURCES})
  target_include_directories(trench_finder_sim PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  # The sidecar's keys go through the schema layer of trench_finder_config (yaml_schema.h).
  target_link_libraries(trench_finder_sim PUBLIC trench_finder_core
    PRIVATE trench_finder_config GDAL::GDAL yaml-cpp)
  target_compile_options(trench_finder_sim PRIVATE ${TF_WARNINGS})
  set_target_properties(trench_finder_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

  file(GLOB TF_MISSION_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/mission/*.cc)
  if(TF_MISSION_SOURCES)
    # buildVersion() (mission/provenance.h): the version and the git commit, taken at every
    # build by cmake/build_version.cmake (rewritten only when it changes).
    set(TF_BUILD_VERSION_CC ${PROJECT_BINARY_DIR}/generated/build_version.cc)
    set(TF_BUILD_VERSION_ARGS -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${TF_BUILD_VERSION_CC}
      -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build_version.cmake)
    execute_process(COMMAND ${CMAKE_COMMAND} ${TF_BUILD_VERSION_ARGS})
    add_custom_target(trench_finder_build_version
      COMMAND ${CMAKE_COMMAND} ${TF_BUILD_VERSION_ARGS}
      BYPRODUCTS ${TF_BUILD_VERSION_CC}
      COMMENT "trench_finder build version")
    add_library(trench_finder_mission ${TF_MISSION_SOURCES} ${TF_BUILD_VERSION_CC})
    add_dependencies(trench_finder_mission trench_finder_build_version)
    target_include_directories(trench_finder_mission PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_include_directories(trench_finder_mission SYSTEM PRIVATE ${TF_OPENCV_INCLUDE})
    # nlohmann-json: every JSON read and write of the mission and evaluation layers (json.h;
    # never the core).
    find_package(nlohmann_json 3.2 REQUIRED)
    target_link_libraries(trench_finder_mission PUBLIC trench_finder_sim trench_finder_config
      nlohmann_json::nlohmann_json PRIVATE ${TF_OPENCV_LIBS} yaml-cpp)
    target_compile_options(trench_finder_mission PRIVATE ${TF_WARNINGS})
    set_target_properties(trench_finder_mission PROPERTIES POSITION_INDEPENDENT_CODE ON)

    # Evaluation (src/eval, trench_finder::eval): the sweep files (yaml-cpp, config's schema
    # layer), the batch runner (missions on std::threads) and the run records. On top of the
    # mission layer; the mission layer never uses it (docs/ARCHITECTURE.md).
    file(GLOB TF_EVAL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/eval/*.cc)
    find_package(Threads REQUIRED)
    add_library(trench_finder_eval ${TF_EVAL_SOURCES})
    target_include_directories(trench_finder_eval PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(trench_finder_eval PUBLIC trench_finder_mission Threads::Threads
      nlohmann_json::nlohmann_json PRIVATE trench_finder_config yaml-cpp)
    target_compile_options(trench_finder_eval PRIVATE ${TF_WARNINGS})
    # Sweep files name their mission files relative to the source tree too (sweep_config.cc).
    target_compile_definitions(trench_finder_eval PRIVATE
      TRENCH_FINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(trench_finder_eval PROPERTIES POSITION_INDEPENDENT_CODE ON)
    # CLI11: the arguments of the runner executables.
    find_package(CLI11 CONFIG REQUIRED)
    if(EXISTS ${PROJECT_SOURCE_DIR}/nodes/mission_runner_main.cc)
      add_executable(trench_finder_mission_runner nodes/mission_runner_main.cc)
      target_link_libraries(trench_finder_mission_runner PRIVATE trench_finder_mission CLI11::CLI11)
      target_compile_options(trench_finder_mission_runner PRIVATE ${TF_WARNINGS})
    endif()
    if(EXISTS ${PROJECT_SOURCE_DIR}/nodes/batch_runner_main.cc)
      add_executable(trench_finder_batch nodes/batch_runner_main.cc)
      target_link_libraries(trench_finder_batch PRIVATE trench_finder_eval CLI11::CLI11)
      target_compile_options(trench_finder_batch PRIVATE ${TF_WARNINGS})
    endif()
  endif()
endif()

# ---------------------------------------------------------------------------
# Tests: one gtest executable per test file, test/ mirrors src/.
# ---------------------------------------------------------------------------
set(TF_ROS_TESTING OFF)
if(TF_WITH_CATKIN AND CATKIN_ENABLE_TESTING)
  set(TF_ROS_TESTING ON)
endif()
if(TRENCH_FINDER_BUILD_TESTS OR TF_ROS_TESTING)
  find_package(GTest REQUIRED)
  # The gtests that exercise threads: the batch runner (runs missions on std::threads) and the
  # stop flag its threads read (set from a signal handler).
  set(TF_THREAD_TESTS eval_batch_runner_test mission_stop_signal_test)
  include(GoogleTest)
  enable_testing()
  function(tf_add_gtest name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_options(${name} PRIVATE ${TF_WARNINGS})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test)
    target_compile_definitions(${name} PRIVATE
      TRENCH_FINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # One ctest entry per gtest case, so counts and failures are per case. The tests that run
    # code on several threads carry the label "threads" (the ThreadSanitizer job of
    # scripts/test.sh runs those: ctest -L threads) and a timeout: a race can lose the count
    # the batch waits on (under TSan they take 54 s together, shared 2 cores).
    set(labels "")
    if(name IN_LIST TF_THREAD_TESTS)
      set(labels PROPERTIES LABELS threads TIMEOUT 600)
    endif()
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 ${labels})
  endfunction()

  # Every test/<dir>/*_test.cc becomes <dir>_<name>, linked with the given libraries.
  # OPENCV: the tests also use OpenCV and yaml-cpp directly.
  function(tf_add_gtest_dir dir)
    cmake_parse_arguments(ARG "OPENCV" "" "LIBS;FILES" ${ARGN})
    if(ARG_FILES)
      list(TRANSFORM ARG_FILES PREPEND ${PROJECT_SOURCE_DIR}/test/${dir}/ OUTPUT_VARIABLE sources)
    else()
      file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/${dir}/*_test.cc)
    endif()
    foreach(src ${sources})
      get_filename_component(n ${src} NAME_WE)
      string(REPLACE "/" "_" prefix ${dir})  # test/core/baselines/x_test.cc: core_baselines_x_test
      tf_add_gtest(${prefix}_${n} ${src} ${ARG_LIBS})
      if(ARG_OPENCV)
        target_include_directories(${prefix}_${n} SYSTEM PRIVATE ${TF_OPENCV_INCLUDE})
        target_link_libraries(${prefix}_${n} PRIVATE ${TF_OPENCV_LIBS} yaml-cpp)
      endif()
    endforeach()
  endfunction()

  # ${out} ON when python3 (TF_PYTHON3: Debian's /usr/bin/python3 first, a pyenv python3 on PATH
  # may lack Debian's packages) can `import ${modules}`; the Python tests run with it.
  function(tf_python_imports out modules)
    find_program(TF_PYTHON3 NAMES python3 HINTS /usr/bin)
    set(ok OFF)
    if(TF_PYTHON3)
      execute_process(COMMAND ${TF_PYTHON3} -c "import ${modules}" RESULT_VARIABLE rc
        OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(ok ON)
      endif()
    endif()
    set(${out} ${ok} PARENT_SCOPE)
  endfunction()
endif()
if(TRENCH_FINDER_BUILD_TESTS)
  tf_add_gtest_dir(core LIBS trench_finder_core)
  tf_add_gtest_dir(core/baselines LIBS trench_finder_core)
  # The decision code of the core does not use the baselines: only the behavior stack does.
  add_test(NAME core_decision_code_excludes_baselines
    COMMAND sh -c "! grep -rln 'core/baselines/' --include=*.h --include=*.cc src/core include/trench_finder/core | grep -v -e '/baselines/' -e 'behavior_stack\\.h'"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(NOT TRENCH_FINDER_CORE_ONLY)
    tf_add_gtest_dir(config LIBS trench_finder_config)
    add_test(NAME config_doc_up_to_date
      COMMAND trench_finder_config_doc --check ${PROJECT_SOURCE_DIR}/docs/CONFIG.md)
    tf_add_gtest_dir(sim OPENCV LIBS trench_finder_sim)
    target_link_libraries(sim_bathymetry_raster_test PRIVATE GDAL::GDAL)  # writes rasters
    if(TARGET trench_finder_mission)
      tf_add_gtest_dir(mission OPENCV LIBS trench_finder_mission)
      tf_add_gtest_dir(eval LIBS trench_finder_eval)
      # The runners' command lines (CLI11): the test runs the executables.
      if(TARGET mission_runner_cli_test AND TARGET trench_finder_batch)
        target_compile_definitions(mission_runner_cli_test PRIVATE
          TF_MISSION_RUNNER="$<TARGET_FILE:trench_finder_mission_runner>"
          TF_BATCH="$<TARGET_FILE:trench_finder_batch>")
        add_dependencies(mission_runner_cli_test trench_finder_mission_runner trench_finder_batch)
      endif()
      # Distributed sweeps (scripts/dask_sweep.py, docs/SWEEPS.md): a small sweep on a 2-worker
      # Dask LocalCluster against the batch itself, when a python3 with dask.distributed is there.
      if(TARGET trench_finder_batch)
        tf_python_imports(TF_DASK_OK "distributed")
        if(TF_DASK_OK)
          add_test(NAME dask_sweep_local_cluster COMMAND ${TF_PYTHON3}
            ${PROJECT_SOURCE_DIR}/test/scripts/dask_sweep_test.py
            --batch $<TARGET_FILE:trench_finder_batch>
            --script ${PROJECT_SOURCE_DIR}/scripts/dask_sweep.py
            --sweep ${PROJECT_SOURCE_DIR}/test/scripts/dask_small.yaml
            --work ${PROJECT_BINARY_DIR}/dask_sweep_test)
          # Two worker processes: ctest -j2 runs nothing beside it.
          set_tests_properties(dask_sweep_local_cluster PROPERTIES TIMEOUT 300 PROCESSORS 2)
        else()
          message(STATUS "dask_sweep_local_cluster test skipped: no python3 with dask.distributed "
            "(scripts/install_deps.sh installs python3-distributed)")
        endif()
      endif()
      # The duplicate-code check of scripts/test.sh (scripts/check_duplicates.py), on small
      # hand-made trees.
      tf_python_imports(TF_DUPCHECK_PY_OK "argparse")
      if(TF_DUPCHECK_PY_OK)
        add_test(NAME duplicate_check_script COMMAND ${TF_PYTHON3}
          ${PROJECT_SOURCE_DIR}/test/scripts/check_duplicates_test.py)
        set_tests_properties(duplicate_check_script PROPERTIES TIMEOUT 60)
      endif()
      # The sweep analysis (scripts/results/: docs/RESULTS.md, its figures, the claims of
      # config/results/claims.yaml) on the fixture test/scripts/results_fixture/.
      tf_python_imports(TF_RESULTS_PY_OK "pandas, matplotlib, jinja2, yaml")
      if(TF_RESULTS_PY_OK)
        add_test(NAME results_analysis COMMAND ${TF_PYTHON3}
          ${PROJECT_SOURCE_DIR}/test/scripts/results_test.py)
        set_tests_properties(results_analysis PROPERTIES TIMEOUT 120)
      else()
        message(STATUS "results_analysis test skipped: no python3 with pandas, matplotlib, jinja2 "
          "and yaml (scripts/install_deps.sh installs them)")
      endif()
    endif()
    # The ROS edge's ROS-free parts (the node's input gate).
    tf_add_gtest_dir(ros LIBS trench_finder_core FILES input_gate_test.cc)
  endif()
endif()

# ---------------------------------------------------------------------------
# ROS 1 layer (catkin workspace only): the behavior node and the simulator node, in two
# libraries (trench_finder_ros: behavior side, trench_finder_ros_sim: simulator side).
# ---------------------------------------------------------------------------
if(TF_WITH_CATKIN AND TARGET trench_finder_config)
  # Behavior side: the ROS edge (conversions, parameters, the behavior's files) and the
  # behavior node. The core, the config layer, catkin's libraries and yaml-cpp only: no
  # simulator, no mission layer, no OpenCV (checked by the test ros_behavior_links_core_only).
  set(TF_ROS_SIM_SOURCES ${PROJECT_SOURCE_DIR}/src/ros/sim_node.cc)
  file(GLOB TF_ROS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ros/*.cc)
  list(REMOVE_ITEM TF_ROS_SOURCES ${TF_ROS_SIM_SOURCES})
  add_library(trench_finder_ros ${TF_ROS_SOURCES})
  target_include_directories(trench_finder_ros PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> ${catkin_INCLUDE_DIRS})
  target_link_libraries(trench_finder_ros PUBLIC trench_finder_core trench_finder_config
    ${catkin_LIBRARIES} yaml-cpp)
  target_compile_options(trench_finder_ros PRIVATE ${TF_WARNINGS})
  add_dependencies(trench_finder_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
  # Executables trench_finder_behavior and trench_finder_sim (the targets carry a _node
  # suffix: the simulator library is already the target trench_finder_sim).
  add_executable(trench_finder_behavior_node nodes/behavior_node_main.cc)
  set_target_properties(trench_finder_behavior_node PROPERTIES OUTPUT_NAME trench_finder_behavior)
  target_link_libraries(trench_finder_behavior_node PRIVATE trench_finder_ros)
  target_compile_options(trench_finder_behavior_node PRIVATE ${TF_WARNINGS})
  set(TF_ROS_INSTALL trench_finder_ros trench_finder_behavior_node)

  # Sim side: the simulator node, on the headless runner's plant, recorder and outputs.
  if(TARGET trench_finder_mission)
    add_library(trench_finder_ros_sim ${TF_ROS_SIM_SOURCES})
    target_include_directories(trench_finder_ros_sim SYSTEM PRIVATE ${TF_OPENCV_INCLUDE})
    target_link_libraries(trench_finder_ros_sim PUBLIC trench_finder_ros trench_finder_mission)
    target_compile_options(trench_finder_ros_sim PRIVATE ${TF_WARNINGS})
    add_executable(trench_finder_sim_node nodes/sim_node_main.cc)
    set_target_properties(trench_finder_sim_node PROPERTIES OUTPUT_NAME trench_finder_sim)
    target_link_libraries(trench_finder_sim_node PRIVATE trench_finder_ros_sim)
    target_compile_options(trench_finder_sim_node PRIVATE ${TF_WARNINGS})
    list(APPEND TF_ROS_INSTALL trench_finder_ros_sim trench_finder_sim_node
      trench_finder_mission_runner trench_finder_batch)
  endif()
  install(TARGETS ${TF_ROS_INSTALL}
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  file(GLOB TF_PY_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/*.py)
  if(TF_PY_SCRIPTS)
    catkin_install_python(PROGRAMS ${TF_PY_SCRIPTS} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  endif()
  if(TF_ROS_TESTING AND TARGET trench_finder_mission)
    # The node gtests link the behavior side; those that check it against the mission
    # layer (the same files, the same configuration, a real mission's tracker) also the
    # mission layer, as a reference only.
    set(TF_ROS_GTESTS_WITH_MISSION behavior_files_test conversions_test)
    file(GLOB TF_ROS_GTESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*_test.cc)
    foreach(src ${TF_ROS_GTESTS})
      get_filename_component(n ${src} NAME_WE)
      if(n STREQUAL "input_gate_test")
        continue()
      endif()
      tf_add_gtest(ros_${n} ${src} trench_finder_ros)
      if(n IN_LIST TF_ROS_GTESTS_WITH_MISSION)
        target_link_libraries(ros_${n} PRIVATE trench_finder_mission)
      endif()
    endforeach()
    # The behavior node links no simulator, mission or OpenCV code: its ELF dependencies
    # (ldd) and symbols (nm), against the simulator node's as a control.
    add_test(NAME ros_behavior_links_core_only COMMAND ${CMAKE_COMMAND}
      -DBEHAVIOR=$<TARGET_FILE:trench_finder_behavior_node>
      -DBEHAVIOR_LIB=$<TARGET_FILE:trench_finder_ros>
      -DSIM=$<TARGET_FILE:trench_finder_sim_node>
      -P ${PROJECT_SOURCE_DIR}/test/ros/behavior_links_core_only.cmake)
    find_package(rostest REQUIRED)
    file(GLOB TF_ROSTESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*.test)
    foreach(t ${TF_ROSTESTS})
      file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${t})
      add_rostest(${rel})
    endforeach()
  endif()
endif()

# ---------------------------------------------------------------------------
# Benchmarks (Google Benchmark, when installed).
# ---------------------------------------------------------------------------
if(TRENCH_FINDER_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB TF_BENCHMARKS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/benchmarks/*_benchmark.cc)
    foreach(src ${TF_BENCHMARKS})
      get_filename_component(n ${src} NAME_WE)
      if(n STREQUAL "mission_benchmark" AND NOT TARGET trench_finder_mission)
        continue()
      endif()
      add_executable(${n} ${src})
      if(n STREQUAL "mission_benchmark")
        target_link_libraries(${n} PRIVATE trench_finder_mission)
        target_compile_definitions(${n} PRIVATE TRENCH_FINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      endif()
      target_link_libraries(${n} PRIVATE trench_finder_core benchmark::benchmark)
      target_include_directories(${n} PRIVATE ${PROJECT_SOURCE_DIR}/test)
      target_compile_options(${n} PRIVATE ${TF_WARNINGS})
    endforeach()
  endif()
endif()

# ---------------------------------------------------------------------------
# Plain CMake install: the core (and the YAML loader when built) as a CMake package,
# find_package(trench_finder) -> trench_finder::core, trench_finder::config (README,
# "Building the core alone"). Tested by the install_consumer test below.
# ---------------------------------------------------------------------------
if(NOT TF_WITH_CATKIN)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(TF_EXPORT_TARGETS trench_finder_core)
  set(TF_EXPORT_CONFIG OFF)
  if(TARGET trench_finder_config)
    list(APPEND TF_EXPORT_TARGETS trench_finder_config)
    set(TF_EXPORT_CONFIG ON)
  endif()
  install(TARGETS ${TF_EXPORT_TARGETS} EXPORT trench_finderTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/trench_finder/core
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/trench_finder)
  if(TF_EXPORT_CONFIG)
    install(DIRECTORY include/trench_finder/config
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/trench_finder)
    install(FILES config/trench_finder.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/trench_finder)
  endif()
  set(TF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/trench_finder)
  install(EXPORT trench_finderTargets NAMESPACE trench_finder:: DESTINATION ${TF_CMAKE_DIR})
  configure_package_config_file(cmake/trench_finderConfig.cmake.in
    ${PROJECT_BINARY_DIR}/trench_finderConfig.cmake INSTALL_DESTINATION ${TF_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/trench_finderConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/trench_finderConfig.cmake
    ${PROJECT_BINARY_DIR}/trench_finderConfigVersion.cmake DESTINATION ${TF_CMAKE_DIR})
  if(TRENCH_FINDER_BUILD_TESTS AND NOT TRENCH_FINDER_SANITIZE)
    # Install this build into build/<dir>/install_test and build a firmware-style consumer
    # against it (test/install/consumer).
    add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DGENERATOR=${CMAKE_GENERATOR}"
      -P ${PROJECT_SOURCE_DIR}/test/install/consumer_test.cmake)
    set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
  endif()
endif()

if(TF_WITH_CATKIN)
  install(TARGETS trench_finder_core trench_finder_config
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(DIRECTORY include/trench_finder/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
  install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()

# ---------------------------------------------------------------------------
# libFuzzer targets (test/fuzz, docs/FUZZING.md; scripts/fuzz.sh builds and runs them): a
# separate configure with clang, -DTRENCH_FINDER_FUZZ=ON and
# -DTRENCH_FINDER_SANITIZE="address;undefined". Every library of the project is instrumented
# for coverage (-fsanitize=fuzzer-no-link); each target links libFuzzer's main. Never part of
# the gcc builds.
# ---------------------------------------------------------------------------
option(TRENCH_FINDER_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(TRENCH_FINDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRENCH_FINDER_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  if(NOT TRENCH_FINDER_SANITIZE)
    message(FATAL_ERROR "TRENCH_FINDER_FUZZ needs -DTRENCH_FINDER_SANITIZE=\"address;undefined\"")
  endif()
  if(NOT TARGET trench_finder_eval)
    message(FATAL_ERROR "TRENCH_FINDER_FUZZ needs the full build (not TRENCH_FINDER_CORE_ONLY)")
  endif()
  foreach(lib trench_finder_baselines trench_finder_core trench_finder_config trench_finder_sim
      trench_finder_mission trench_finder_eval)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  # target name -> its libraries
  set(TF_FUZZ_TARGETS config_loader mission_loader sweep_loader bathymetry sensor_stream)
  set(TF_FUZZ_LIBS_config_loader trench_finder_config yaml-cpp)
  set(TF_FUZZ_LIBS_mission_loader trench_finder_mission)
  set(TF_FUZZ_LIBS_sweep_loader trench_finder_eval)
  set(TF_FUZZ_LIBS_bathymetry trench_finder_sim GDAL::GDAL)
  set(TF_FUZZ_LIBS_sensor_stream trench_finder_core)
  foreach(t ${TF_FUZZ_TARGETS})
    add_executable(fuzz_${t} test/fuzz/${t}_fuzz.cc)
    target_link_libraries(fuzz_${t} PRIVATE ${TF_FUZZ_LIBS_${t}})
    target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/test)
    target_compile_options(fuzz_${t} PRIVATE ${TF_WARNINGS} -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${t} PRIVATE TRENCH_FINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
  add_custom_target(fuzz_all)
  foreach(t ${TF_FUZZ_TARGETS})
    add_dependencies(fuzz_all fuzz_${t})
  endforeach()
endif()
