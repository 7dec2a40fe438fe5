# 3.12 for file(GLOB CONFIGURE_DEPENDS); Ubuntu 20.04 (ROS Noetic) has 3.16, Debian 12 has 3.25.
cmake_minimum_required(VERSION 3.12)
project(active_jammer_localization)

# MRPT 2 requires C++17; plain ISO C++ (no GNU extensions), so GCC and Clang compile the same language.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(AJL_USE_LBFGSPP "Fit GP hyperparameters with LBFGSpp's L-BFGS-B when its headers are found (else NLopt)" ON)
option(AJL_WERROR "Treat compiler warnings in this package's code as errors" OFF)
option(AJL_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer; any report fails the tests" OFF)

add_compile_options(-Wall -Wextra)
if(AJL_SANITIZE)
  # Before find_package(catkin), so a gtest that catkin builds from source is instrumented too. Every report is
  # fatal (-fno-sanitize-recover=all); -g1 gives the reports file:line, frame pointers whole stacks. These options
  # come after the build type's flags: -O1 (fast enough, exact stacks) and assertions on (-UNDEBUG), so Eigen's
  # index checks catch what ASan cannot see (an index past a block but inside the allocation).
  set(AJL_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_options(${AJL_SANITIZE_FLAGS} -fno-omit-frame-pointer -g1 -O1 -UNDEBUG)
  string(REPLACE ";" " " _ajl_sanitize_link "${AJL_SANITIZE_FLAGS}")
  # The sanitizer runtimes go into our executables, so ROS's uninstrumented libraries and Python need no LD_PRELOAD.
  foreach(_kind EXE SHARED MODULE)
    string(APPEND CMAKE_${_kind}_LINKER_FLAGS " ${_ajl_sanitize_link}")
  endforeach()
endif()

# catkin's Python scripts need Debian's interpreter, not a pyenv one that may be first on PATH.
if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by catkin")
endif()

# rosrun skips every executable below <package>/build/ (its find has `! -regex "$pkgdir/build/.*"`), so a devel
# space inside this package's own build/ directory would hide our nodes and tools from rosrun. Keep the devel space
# beside it in <package>/devel and leave build/devel as a link to it, so `source build/devel/setup.bash` still works.
if(NOT DEFINED CATKIN_DEVEL_PREFIX AND CMAKE_BINARY_DIR STREQUAL "${CMAKE_SOURCE_DIR}/build")
  set(CATKIN_DEVEL_PREFIX "${CMAKE_SOURCE_DIR}/devel")
  file(MAKE_DIRECTORY "${CATKIN_DEVEL_PREFIX}")
  if(NOT IS_SYMLINK "${CMAKE_BINARY_DIR}/devel")
    # A real build/devel is a stale devel space of an older layout: generated files only, safe to replace.
    file(REMOVE_RECURSE "${CMAKE_BINARY_DIR}/devel")
    execute_process(COMMAND ${CMAKE_COMMAND} -E create_symlink ../devel "${CMAKE_BINARY_DIR}/devel")
  endif()
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp tf2 tf2_ros std_msgs std_srvs geometry_msgs nav_msgs visualization_msgs diagnostic_msgs diagnostic_updater
  message_generation)
# After find_package(catkin): a gtest that catkin builds from source (ROS Noetic) keeps its own warnings.
if(AJL_WERROR)
  add_compile_options(-Werror)
endif()
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-ros1bridge REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)

# GP hyperparameter fit: NLopt always (it has a rosdep key: libnlopt-dev); LBFGSpp's header-only L-BFGS-B (no
# rosdep key; Debian's liblbfgspp-dev) is the default optimiser when found, so results stay those of docs/RESULTS.md.
find_package(NLopt CONFIG QUIET)
if(NOT TARGET NLopt::nlopt)  # NLopt < 2.6 ships no CMake config
  find_path(AJL_NLOPT_INCLUDE_DIR nlopt.h)
  find_library(AJL_NLOPT_LIBRARY nlopt)
  if(NOT AJL_NLOPT_INCLUDE_DIR OR NOT AJL_NLOPT_LIBRARY)
    message(FATAL_ERROR "NLopt not found: install it with rosdep (key libnlopt-dev) or apt (libnlopt-dev).")
  endif()
  add_library(NLopt::nlopt UNKNOWN IMPORTED)
  set_target_properties(NLopt::nlopt PROPERTIES IMPORTED_LOCATION "${AJL_NLOPT_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${AJL_NLOPT_INCLUDE_DIR}")
endif()
set(AJL_HAVE_LBFGSPP 0)
if(AJL_USE_LBFGSPP)
  find_path(AJL_LBFGSPP_INCLUDE_DIR LBFGSB.h)
  if(AJL_LBFGSPP_INCLUDE_DIR)
    set(AJL_HAVE_LBFGSPP 1)
  endif()
endif()
if(AJL_HAVE_LBFGSPP)
  message(STATUS "GP hyperparameter fit: LBFGSpp (${AJL_LBFGSPP_INCLUDE_DIR}); NLopt also available")
else()
  message(STATUS "GP hyperparameter fit: NLopt L-BFGS (LBFGSpp not found or AJL_USE_LBFGSPP=OFF)")
endif()
find_package(Osmium QUIET)
find_package(EXPAT QUIET)
find_package(ZLIB QUIET)
find_package(BZip2 QUIET)

# ---------------------------------------------------------------------------------------------------------------------
# Messages and services: every file in msg/ and srv/.
file(GLOB AJL_MSG_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.msg)
file(GLOB AJL_SRV_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/srv CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/srv/*.srv)
if(AJL_MSG_FILES)
  add_message_files(FILES ${AJL_MSG_FILES})
endif()
if(AJL_SRV_FILES)
  add_service_files(FILES ${AJL_SRV_FILES})
endif()
if(AJL_MSG_FILES OR AJL_SRV_FILES)
  generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs)
endif()

# Core modules in dependency order: module name, then the core modules it uses.
set(AJL_MODULES world field gp acquisition planning localization cli evaluation)
set(AJL_DEPS_world "")
set(AJL_DEPS_field world)
set(AJL_DEPS_gp "")
set(AJL_DEPS_acquisition gp)
set(AJL_DEPS_planning world)
set(AJL_DEPS_localization world gp acquisition planning)
set(AJL_DEPS_cli "")
set(AJL_DEPS_evaluation localization field world cli)
# Modules only the command-line tools link: not part of ${PROJECT_NAME}_core, so neither the ROS library nor the
# nodes link them, and not exported.
set(AJL_TOOL_MODULES cli evaluation)

set(AJL_CORE_LIBRARIES "")
foreach(m ${AJL_MODULES})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${m}/*.cpp)
  list(FIND AJL_TOOL_MODULES ${m} _tool_only)
  if(_src AND _tool_only EQUAL -1)
    list(APPEND AJL_CORE_LIBRARIES ${PROJECT_NAME}_${m})
  endif()
endforeach()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${AJL_CORE_LIBRARIES} ${PROJECT_NAME}_ros
  CATKIN_DEPENDS roscpp tf2 tf2_ros std_msgs std_srvs geometry_msgs nav_msgs visualization_msgs diagnostic_msgs
                 diagnostic_updater message_runtime
  DEPENDS EIGEN3 OCTOMAP OMPL)

# ---------------------------------------------------------------------------------------------------------------------
# The core stays ROS-free (STYLE.md): refuse to configure if a core file includes ROS headers.
foreach(m ${AJL_MODULES})
  file(GLOB_RECURSE _core_files ${CMAKE_CURRENT_SOURCE_DIR}/src/${m}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/include/${PROJECT_NAME}/${m}/*)
  foreach(f ${_core_files})
    file(STRINGS ${f} _bad REGEX "#include [<\"](ros/|tf2_ros/|tf2/|[a-z_]*_msgs/|cv_bridge|mrpt/ros1bridge)")
    if(_bad)
      message(FATAL_ERROR "Core file ${f} includes ROS headers (${_bad}); keep ROS in src/ros.")
    endif()
  endforeach()
endforeach()
# Ground truth (jammer positions, the true field: field/) and the evaluation's metrics (evaluation/) stay out of
# reach of the modules that estimate, so that a mistake cannot read the answer (DESIGN.md).
foreach(m localization gp acquisition planning)
  file(GLOB_RECURSE _blind_files ${CMAKE_CURRENT_SOURCE_DIR}/src/${m}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/include/${PROJECT_NAME}/${m}/*)
  foreach(f ${_blind_files})
    file(STRINGS ${f} _bad REGEX "#include [<\"](${PROJECT_NAME}/)?(field|evaluation)/")
    if(_bad)
      message(FATAL_ERROR "File ${f} of the ${m} module includes a ground-truth header (${_bad}). Jammer positions "
                          "and the true field are for the field module's simulators and the evaluation's metrics "
                          "only; the ${m} module must work from readings and the map (world/).")
    endif()
  endforeach()
endforeach()

set(AJL_SYSTEM_INCLUDES ${EIGEN3_INCLUDE_DIR} ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
if(Osmium_FOUND)
  list(APPEND AJL_SYSTEM_INCLUDES ${OSMIUM_INCLUDE_DIRS})
endif()

# Third-party libraries each core module links.
set(AJL_EXT_world ${OCTOMAP_LIBRARIES} mrpt::maps yaml-cpp assimp::assimp)
if(NOT Osmium_FOUND)  # Debian's header-only libosmium ships no CMake config
  find_path(AJL_OSMIUM_INCLUDE_DIR osmium/osm.hpp)
  if(AJL_OSMIUM_INCLUDE_DIR AND EXPAT_FOUND AND ZLIB_FOUND AND BZIP2_FOUND)
    set(Osmium_FOUND TRUE)
  endif()
endif()
if(EXPAT_FOUND AND ZLIB_FOUND AND BZIP2_FOUND)
  list(APPEND AJL_EXT_world ${EXPAT_LIBRARIES} ${ZLIB_LIBRARIES} ${BZIP2_LIBRARIES} Threads::Threads)
endif()
set(AJL_EXT_field "")
set(AJL_EXT_gp Threads::Threads NLopt::nlopt)
set(AJL_EXT_acquisition "")
set(AJL_EXT_planning ${OMPL_LIBRARIES})
set(AJL_EXT_localization Threads::Threads)
set(AJL_EXT_cli Boost::program_options)
set(AJL_EXT_evaluation Threads::Threads)

foreach(m ${AJL_MODULES})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${m}/*.cpp)
  if(NOT _src)
    continue()
  endif()
  add_library(${PROJECT_NAME}_${m} ${_src})
  target_include_directories(${PROJECT_NAME}_${m} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_include_directories(${PROJECT_NAME}_${m} SYSTEM PUBLIC ${AJL_SYSTEM_INCLUDES})
  set(_deps "")
  foreach(d ${AJL_DEPS_${m}})
    if(TARGET ${PROJECT_NAME}_${d})
      list(APPEND _deps ${PROJECT_NAME}_${d})
    endif()
  endforeach()
  target_link_libraries(${PROJECT_NAME}_${m} PUBLIC ${_deps} ${AJL_EXT_${m}})
  if(Osmium_FOUND AND m STREQUAL "world")
    target_compile_definitions(${PROJECT_NAME}_${m} PRIVATE AJL_HAVE_OSMIUM=1)
  endif()
  if(m STREQUAL "gp")
    target_compile_definitions(${PROJECT_NAME}_${m} PRIVATE AJL_HAVE_LBFGSPP=${AJL_HAVE_LBFGSPP})
    if(AJL_HAVE_LBFGSPP)
      target_include_directories(${PROJECT_NAME}_${m} SYSTEM PRIVATE ${AJL_LBFGSPP_INCLUDE_DIR})
    endif()
  endif()
  install(TARGETS ${PROJECT_NAME}_${m}
          ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
endforeach()

# Everything ROS-free the robot side uses (no cli, no evaluation) in one interface target.
add_library(${PROJECT_NAME}_core INTERFACE)
target_link_libraries(${PROJECT_NAME}_core INTERFACE ${AJL_CORE_LIBRARIES})

# ---------------------------------------------------------------------------------------------------------------------
# Thin ROS layer: src/ros/*.cpp -> ${PROJECT_NAME}_ros, src/nodes/<exe>.cpp -> one executable per node.
file(GLOB AJL_ROS_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/*.cpp)
if(AJL_ROS_SRC)
  add_library(${PROJECT_NAME}_ros ${AJL_ROS_SRC})
  target_include_directories(${PROJECT_NAME}_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CATKIN_DEVEL_PREFIX}/include)
  target_include_directories(${PROJECT_NAME}_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_ros PUBLIC ${PROJECT_NAME}_core ${catkin_LIBRARIES} mrpt::ros1bridge)
  add_dependencies(${PROJECT_NAME}_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  install(TARGETS ${PROJECT_NAME}_ros
          ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
endif()

file(GLOB AJL_NODE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/nodes/*.cpp)
set(AJL_NODE_TARGETS "")
foreach(f ${AJL_NODE_SRC})
  get_filename_component(exe ${f} NAME_WE)
  add_executable(${exe} ${f})
  target_link_libraries(${exe} ${PROJECT_NAME}_ros)
  add_dependencies(${exe} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  list(APPEND AJL_NODE_TARGETS ${exe})
endforeach()

# ROS-free command-line tools: src/tools/<exe>.cpp, linked against the core and the shared command line only (they
# run without a master); ajl_eval is the one user of the evaluation module.
file(GLOB AJL_TOOL_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/*.cpp)
set(AJL_TOOL_TARGETS "")
foreach(f ${AJL_TOOL_SRC})
  get_filename_component(exe ${f} NAME_WE)
  add_executable(${exe} ${f})
  target_link_libraries(${exe} ${PROJECT_NAME}_core ${PROJECT_NAME}_cli)
  if(exe STREQUAL "ajl_eval")
    target_link_libraries(${exe} ${PROJECT_NAME}_evaluation)
  endif()
  list(APPEND AJL_TOOL_TARGETS ${exe})
endforeach()

install(TARGETS ${AJL_NODE_TARGETS} ${AJL_TOOL_TARGETS} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
foreach(d launch config rviz maps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d})
    install(DIRECTORY ${d} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  endif()
endforeach()
file(GLOB AJL_PY_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.py)
if(AJL_PY_SCRIPTS)
  catkin_install_python(PROGRAMS ${AJL_PY_SCRIPTS} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
# ajl_eval finds its plot script at <prefix>/share/<package>/scripts/ (evaluation/plots.h): installed there, and
# linked to the same place in the devel space so that a sourced devel space works the same way.
install(PROGRAMS scripts/plot_results.py DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
set(AJL_DEVEL_PLOT_SCRIPT ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts/plot_results.py)
file(MAKE_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
file(REMOVE ${AJL_DEVEL_PLOT_SCRIPT})
execute_process(COMMAND ${CMAKE_COMMAND} -E create_symlink ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_results.py
                        ${AJL_DEVEL_PLOT_SCRIPT})

# ---------------------------------------------------------------------------------------------------------------------
# Tests: test/<module>/test_*.cpp -> one gtest binary per module; test/ros/<name>.test + <name>.cpp -> rostest.
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  set(AJL_TEST_DEFS TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
                    AJL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  foreach(m ${AJL_MODULES})
    file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/${m}/test_*.cpp)
    if(_tests AND TARGET ${PROJECT_NAME}_${m})
      catkin_add_gtest(test_${m} ${_tests} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_main.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      target_include_directories(test_${m} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
      target_link_libraries(test_${m} ${PROJECT_NAME}_${m} ${PROJECT_NAME}_core)
      target_compile_definitions(test_${m} PRIVATE ${AJL_TEST_DEFS})
    endif()
  endforeach()
  if(TARGET test_cli)
    add_dependencies(test_cli ${AJL_TOOL_TARGETS})  # test/cli/test_tools.cpp runs every tool
  endif()

  # test/ros/test_<class>.cpp without a .test file: gtests of the ROS layer that need no master, in one binary.
  file(GLOB _ros_cpp CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_*.cpp)
  set(_ros_unit_tests "")
  foreach(f ${_ros_cpp})
    get_filename_component(name ${f} NAME_WE)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/${name}.test)
      list(APPEND _ros_unit_tests ${f})
    endif()
  endforeach()
  if(_ros_unit_tests AND TARGET ${PROJECT_NAME}_ros)
    catkin_add_gtest(test_ros ${_ros_unit_tests} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_main.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    target_link_libraries(test_ros ${PROJECT_NAME}_ros)
    target_compile_definitions(test_ros PRIVATE ${AJL_TEST_DEFS})
  endif()

  file(GLOB _rostests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${_rostests})
    get_filename_component(name ${t} NAME_WE)
    set(cpp ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/${name}.cpp)
    if(EXISTS ${cpp})
      add_rostest_gtest(${name} test/ros/${name}.test ${cpp})
      target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CATKIN_DEVEL_PREFIX}/include)
      target_include_directories(${name} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
      target_link_libraries(${name} ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
      target_compile_definitions(${name} PRIVATE ${AJL_TEST_DEFS})
      add_dependencies(${name} ${AJL_NODE_TARGETS} ${AJL_TOOL_TARGETS} ${${PROJECT_NAME}_EXPORTED_TARGETS})
    else()
      add_rostest(test/ros/${name}.test DEPENDENCIES ${AJL_NODE_TARGETS} ${AJL_TOOL_TARGETS})
    endif()
  endforeach()
endif()

# ---------------------------------------------------------------------------------------------------------------------
# Sanitized test runs: the runtime options of every test (and of the nodes rostest starts, which inherit them), and
# two fixture tests around the suite: reports are logged to files (a node's report at shutdown would not fail its
# rostest otherwise) and the last test fails if any file is there. Leak checking stays on for the nodes too: ROS's
# uninstrumented libraries leak nothing LeakSanitizer sees at a node's normal exit, so no suppression file is needed.
if(AJL_SANITIZE AND CATKIN_ENABLE_TESTING)
  set(AJL_SANITIZER_REPORTS ${CMAKE_CURRENT_BINARY_DIR}/sanitizer-reports)
  set(AJL_SANITIZER_ENV
      "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:log_path=${AJL_SANITIZER_REPORTS}/report"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:log_path=${AJL_SANITIZER_REPORTS}/report")
  get_property(_ajl_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${_ajl_tests} PROPERTIES ENVIRONMENT "${AJL_SANITIZER_ENV}"
                       FIXTURES_REQUIRED ajl_sanitizer_reports)
  add_test(NAME ajl_sanitizer_reports_clear
           COMMAND ${CMAKE_COMMAND} -DREPORT_DIR=${AJL_SANITIZER_REPORTS} -DMODE=clear
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizer_reports.cmake)
  add_test(NAME ajl_sanitizer_reports_check
           COMMAND ${CMAKE_COMMAND} -DREPORT_DIR=${AJL_SANITIZER_REPORTS} -DMODE=check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizer_reports.cmake)
  set_tests_properties(ajl_sanitizer_reports_clear PROPERTIES FIXTURES_SETUP ajl_sanitizer_reports)
  set_tests_properties(ajl_sanitizer_reports_check PROPERTIES FIXTURES_CLEANUP ajl_sanitizer_reports)
endif()
