# Tests: Catch2 v2 (Debian's catch2 package), registered with CTest.
# Every folder below is one test executable built from its *_test.cpp files (several
# translation units each), so adding a test file needs no CMake edit.
find_package(Catch2 2.13 REQUIRED)
# Unity builds: a folder's test files compile as unity translation units, so the
# simulator, integrator and Catch2 instantiations they share are compiled once per batch (the
# Release test build: 580 -> 385 CPU-s). Each test file's body is its own namespace,
# STORESEP_UNITY_ID (CMake's unique id per file), so helpers of two files do not collide.
# One unity file per folder (batches of up to 32 files): each batch re-instantiates what the
# folder's files share and reloads the precompiled header, so one file per folder is cheaper
# (measured on the Release test build: aero_panel's 3 batches of 8 cost 52 CPU-s, one 35;
# case_file 44 -> 36, aero_aircraft 31 -> 20, aero_store 32 -> 25, simulator 40 -> 35). The largest
# unity file (about 35 CPU-s) is short against the build, so it does not lengthen the critical path.
option(STORESEP_UNITY_TESTS "Compile each test folder's files as unity translation units" ON)
set(STORESEP_UNITY_BATCH_SIZE 32 CACHE STRING "Test files per unity translation unit")
include(Catch)

add_library(storesep_catch_main STATIC support/catch_main.cpp)
# Catch2's own implementation (std::regex inside) trips GCC 12's -Wmaybe-uninitialized at -O1
# with the sanitizers; it is third-party code, so that one warning is not an error there.
# It is compiled at -O0 (after the build type's flags, so it wins): Catch2's runner is not what
# the tests measure (measured: 17.4 CPU-s at -O1, 12.9 at -O0).
set_source_files_properties(support/catch_main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-O0")
# The tests use the compiled-once form (storesep::compiled, include/storesep/core/config.hpp);
# the header-only form is built by tests/consumer and the fuzz target.
target_link_libraries(storesep_catch_main PUBLIC Catch2::Catch2 storesep::compiled storesep_warnings)
target_include_directories(storesep_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Release compiles the tests at -O1 (after the build type's -O3, so it wins): -O3's extra
# inlining and vectorisation cost a test file 40 % more compile time than -O2 (18 against
# 12.5 CPU-s for simulator/restart_test.cpp), and -O2 another 34 % over -O1 (39 against 29 CPU-s
# for the simulator folder's unity file), for code whose speed nobody measures (the Release tests
# run in about a minute either way). No fast-math at any level, so the results are the same; the
# library (src/), the benchmarks and the examples stay at -O3.
target_compile_options(storesep_catch_main PUBLIC $<$<CONFIG:Release>:-O1>)

# One precompiled header for every test executable: Catch2, Eigen and the standard library
# (tests/support/precompiled.hpp), parsed once instead of once per test file.
add_library(storesep_test_pch OBJECT support/precompiled.cpp)
target_link_libraries(storesep_test_pch PRIVATE storesep_catch_main)
if(TARGET nlohmann_json::nlohmann_json)
  target_link_libraries(storesep_test_pch PRIVATE nlohmann_json::nlohmann_json)
endif()
target_precompile_headers(storesep_test_pch PRIVATE support/precompiled.hpp)

file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} OR dir STREQUAL "support" OR dir STREQUAL "compile_fail"
     OR dir STREQUAL "fuzz" OR dir STREQUAL "header_only_check")
    continue()
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  foreach(src IN LISTS sources)   # the unity-build convention above, checked at configure time
    file(STRINGS ${src} unity_namespace REGEX "^namespace STORESEP_UNITY_ID {" LIMIT_COUNT 1)
    if(NOT unity_namespace)
      message(FATAL_ERROR "${src}: put the file's body (after its includes) in `namespace STORESEP_UNITY_ID {` ... `}` "
                          "(tests/CMakeLists.txt: unity builds)")
    endif()
  endforeach()
  set(target storesep_${dir}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE storesep_catch_main)
  if(TARGET nlohmann_json::nlohmann_json)
    target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)
  endif()
  target_precompile_headers(${target} REUSE_FROM storesep_test_pch)
  if(STORESEP_UNITY_TESTS)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${STORESEP_UNITY_BATCH_SIZE}
                                               UNITY_BUILD_UNIQUE_ID STORESEP_UNITY_ID)
  endif()
  target_compile_definitions(${target} PRIVATE STORESEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/cases")
  if(dir STREQUAL "integrators" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # At -O1 GCC 12 inlines odeint's copies of its (deliberately uninitialised) scratch states
    # differently and reports them inside Eigen's headers, where the pragmas of
    # integrators/odeint.hpp (STORESEP_ODEINT_COPIES_SCRATCH) cannot reach: the same false
    # positive, silenced for the odeint tests only.
    target_compile_options(${target} PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
  catch_discover_tests(${target} TEST_PREFIX "${dir}: " PROPERTIES TIMEOUT 600)
endforeach()

# Compile-fail tests: each program must fail to compile with the diagnostic its first line
# names ("// expected-error: <regex>").
file(GLOB compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
get_target_property(eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
# The compiler's own include directories (Boost's is /usr/include on Debian) must not be passed
# again as -isystem: that reorders them and breaks libstdc++'s #include_next <math.h>.
set(compile_fail_includes -I${PROJECT_SOURCE_DIR}/include)
foreach(dir IN LISTS eigen_inc Boost_INCLUDE_DIRS)
  if(NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    list(APPEND compile_fail_includes -isystem ${dir})
  endif()
endforeach()
# One precompiled header of what they include (the simulator and Boost.Odeint), built with the
# same command line: each compile-fail program parses it in 2-4 s instead of 5-9 s (their
# diagnostics are the same: they come from the program's own instantiations). A missing or
# unusable precompiled header only costs time (-include reads the header itself).
set(compile_fail_pch_dir ${CMAKE_CURRENT_BINARY_DIR}/compile_fail_pch)
file(WRITE ${compile_fail_pch_dir}/compile_fail_pch.hpp
     "#include \"storesep/simulator.hpp\"\n#include \"storesep/integrators/odeint.hpp\"\n")
if(NOT STORESEP_SANITIZE)  # the sanitizer configuration does not run the compile-fail tests
  add_custom_command(OUTPUT ${compile_fail_pch_dir}/compile_fail_pch.hpp.gch
                     COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 ${compile_fail_includes} -x c++-header
                             -MD -MF ${compile_fail_pch_dir}/compile_fail_pch.d
                             ${compile_fail_pch_dir}/compile_fail_pch.hpp -o ${compile_fail_pch_dir}/compile_fail_pch.hpp.gch
                     DEPENDS ${compile_fail_pch_dir}/compile_fail_pch.hpp
                     DEPFILE ${compile_fail_pch_dir}/compile_fail_pch.d
                     COMMENT "Precompiled header of the compile-fail tests" VERBATIM)
  add_custom_target(storesep_compile_fail_pch ALL DEPENDS ${compile_fail_pch_dir}/compile_fail_pch.hpp.gch)
endif()
list(APPEND compile_fail_includes -include ${compile_fail_pch_dir}/compile_fail_pch.hpp)

# Every program's control twin (the same program with -DSTORESEP_COMPILE_FAIL_CONTROL, the one
# change that makes it right) must compile, so a compile-fail test cannot pass on an unrelated
# error. The twins are compiled together, as one generated unit that includes each program in
# its own namespace (after their headers, which are then no-ops): 3 s for all of them instead
# of 2-4 s each (CI's budget). A twin that fails names its file in the diagnostic.
set(compile_fail_controls ${CMAKE_CURRENT_BINARY_DIR}/compile_fail_controls.cpp)
set(controls_headers "")
set(controls_programs "")
foreach(src IN LISTS compile_fail_sources)
  get_filename_component(name ${src} NAME_WE)
  file(STRINGS ${src} first_line LIMIT_COUNT 1)
  string(REGEX REPLACE "^// expected-error: " "" expected "${first_line}")
  add_test(NAME "compile_fail: ${name}"
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${compile_fail_includes} ${src})
  set_tests_properties("compile_fail: ${name}" PROPERTIES WILL_FAIL FALSE
                       PASS_REGULAR_EXPRESSION "${expected}")
  file(READ ${src} text)
  if(NOT text MATCHES "STORESEP_COMPILE_FAIL_CONTROL")
    message(FATAL_ERROR "${src}: a compile-fail test needs a control twin: an #ifdef STORESEP_COMPILE_FAIL_CONTROL "
                        "branch that makes the program compile")
  endif()
  file(STRINGS ${src} includes REGEX "^#include ")
  list(APPEND controls_headers ${includes})
  string(APPEND controls_programs "namespace control_${name} {\n#include \"${src}\"\n}  // namespace control_${name}\n")
endforeach()
list(REMOVE_DUPLICATES controls_headers)
list(JOIN controls_headers "\n" controls_headers)
file(CONFIGURE OUTPUT ${compile_fail_controls}
     CONTENT "// Generated by tests/CMakeLists.txt: every compile-fail program's control twin.\n#define STORESEP_COMPILE_FAIL_CONTROL\n${controls_headers}\n${controls_programs}")
add_test(NAME "compile_fail: every program's control twin compiles"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${compile_fail_includes} ${compile_fail_controls})

# The include direction of include/storesep/ (scripts/check_layers.sh), and a control that the
# check fails on a header that includes a layer above its own.
add_test(NAME "layers: every include runs down the layers"
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME "layers: the check fails on an include that runs up"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layers_control
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/support/layers_control.cmake)
set_tests_properties("layers: the check fails on an include that runs up" PROPERTIES
                     PASS_REGULAR_EXPRESSION "core/frames.hpp:[0-9]+ includes storesep/simulator.hpp")

# Every ```cpp block of README.md is a program: written to the build tree at configure time,
# compiled against storesep::compiled and run, so the README's snippets cannot rot. Release
# only: under the sanitizers they would only repeat what the tests run (12 CPU-s of CI).
if(NOT STORESEP_SANITIZE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
  file(READ ${PROJECT_SOURCE_DIR}/README.md readme_text)
  string(REPLACE ";" "<storesep-semicolon>" readme_text "${readme_text}")   # CMake lists split at ';'
  string(REGEX MATCHALL "```cpp\n[^`]*```" readme_snippets "${readme_text}")
  set(snippet_number 0)
  foreach(snippet IN LISTS readme_snippets)
    math(EXPR snippet_number "${snippet_number} + 1")
    string(REGEX REPLACE "^```cpp\n" "" snippet "${snippet}")
    string(REGEX REPLACE "```$" "" snippet "${snippet}")
    string(REPLACE "<storesep-semicolon>" ";" snippet "${snippet}")
    set(snippet_file ${CMAKE_CURRENT_BINARY_DIR}/readme_snippets/readme_snippet_${snippet_number}.cpp)
    file(CONFIGURE OUTPUT ${snippet_file} CONTENT "// README.md, cpp block ${snippet_number} (generated)\n${snippet}" @ONLY)
    add_executable(storesep_readme_snippet_${snippet_number} ${snippet_file})
    target_link_libraries(storesep_readme_snippet_${snippet_number} PRIVATE storesep::compiled storesep_warnings)
    add_test(NAME "readme: snippet ${snippet_number}" COMMAND storesep_readme_snippet_${snippet_number})
  endforeach()
  if(snippet_number EQUAL 0)
    message(FATAL_ERROR "README.md: no ```cpp block found for the README snippet tests")
  endif()
endif()

# The header-only form (include/storesep/core/config.hpp): one translation unit that includes
# every header with an implementation file (header_only_check/headers.hpp), linked without
# storesep::compiled. Its symbol table must hold no strong storesep symbol (a definition that is
# not `inline`, which two such units would fail to link on: header_only_check/strong_symbols.cmake,
# with a control that must fail), and the program checks a small vortex lattice
# (header_only_check/main.cpp). Built in the Release configuration only (the sanitizer build
# compiles the same definitions through storesep::compiled). Measured: the two linked units it
# replaces cost 101 CPU-s of CI's Release build, this one about half.
if(NOT STORESEP_SANITIZE)
  add_executable(storesep_header_only_check header_only_check/main.cpp)
  # Unoptimised (-O0 after the build type's -O3): it costs about half the compile time.
  target_compile_options(storesep_header_only_check PRIVATE -O0)
  target_link_libraries(storesep_header_only_check PRIVATE storesep::storesep nlohmann_json::nlohmann_json
                                                           storesep_warnings)
  add_test(NAME "header_only: the header-only form builds and evaluates a vortex lattice"
           COMMAND storesep_header_only_check)
  add_test(NAME "header_only: every storesep definition is inline (no strong symbol)"
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:storesep_header_only_check>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/header_only_check/strong_symbols.cmake)
  add_executable(storesep_strong_symbol_control header_only_check/strong_symbol_control.cpp)
  target_compile_options(storesep_strong_symbol_control PRIVATE -O0)
  add_test(NAME "header_only: the symbol check fails on a definition without inline"
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:storesep_strong_symbol_control>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/header_only_check/strong_symbols.cmake)
  set_tests_properties("header_only: the symbol check fails on a definition without inline" PROPERTIES
                       PASS_REGULAR_EXPRESSION "strong storesep symbols.*definition_without_inline")
endif()
