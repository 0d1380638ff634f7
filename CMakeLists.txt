cmake_minimum_required(VERSION 3.18)
project(drawbar VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DRAWBAR_WERROR   "Treat warnings as errors" OFF)
option(DRAWBAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DRAWBAR_TESTS    "Build the tests" ON)

# Results must not depend on how the compiler contracts a*b+c: keep IEEE
# semantics so that every build (and every thread count) gives the same bits.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(DRAWBAR_WERROR)
  add_compile_options(-Werror)
endif()
if(DRAWBAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(CMINPACK REQUIRED IMPORTED_TARGET cminpack)
pkg_check_modules(INIH     REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(PLPLOT   REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(LAPACKE  REQUIRED IMPORTED_TARGET lapacke)
find_package(OpenMP REQUIRED COMPONENTS C)
find_library(CSV_LIB NAMES csv REQUIRED)   # libcsv-dev ships no .pc file
find_library(M_LIB m)

# ---- the library: physics and numerics, never prints -------------------
# one source of the version: project() above -> drawbar_version.h
configure_file(${PROJECT_SOURCE_DIR}/include/drawbar_version.h.in
               ${PROJECT_BINARY_DIR}/include/drawbar_version.h @ONLY)
file(GLOB DRAWBAR_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.c)
add_library(drawbar STATIC ${DRAWBAR_SRC})
target_include_directories(drawbar PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
                                   PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(drawbar PUBLIC PkgConfig::CMINPACK PkgConfig::LAPACKE OpenMP::OpenMP_C ${CSV_LIB} ${M_LIB})

# ---- the command-line tool: parses, validates, prints, plots ------------
file(GLOB DRAWBAR_CLI_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.c)
list(FILTER DRAWBAR_CLI_SRC EXCLUDE REGEX ".*/main\\.c$")
add_library(drawbar_cli STATIC ${DRAWBAR_CLI_SRC})
target_include_directories(drawbar_cli PUBLIC ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(drawbar_cli PUBLIC drawbar PkgConfig::PLPLOT)
if(EXISTS ${PROJECT_SOURCE_DIR}/cli/main.c)
  add_executable(drawbar_exe cli/main.c)
  set_target_properties(drawbar_exe PROPERTIES OUTPUT_NAME drawbar)
  target_link_libraries(drawbar_exe PRIVATE drawbar_cli)
endif()

# ---- benchmark (not a test) ----------------------------------------------
file(GLOB DRAWBAR_BENCH_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.c)
if(DRAWBAR_BENCH_SRC)
  add_executable(drawbar_bench ${DRAWBAR_BENCH_SRC})
  target_link_libraries(drawbar_bench PRIVATE drawbar_cli)
endif()

if(TARGET drawbar_exe)
  install(TARGETS drawbar_exe RUNTIME DESTINATION bin)
endif()
install(FILES doc/drawbar.1 DESTINATION share/man/man1 OPTIONAL)

# ---- tests ---------------------------------------------------------------
if(DRAWBAR_TESTS)
  enable_testing()
  pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
  file(GLOB DRAWBAR_TESTS_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.c)
  foreach(t ${DRAWBAR_TESTS_SRC})
    get_filename_component(name ${t} NAME_WE)
    add_executable(${name} ${t})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(${name} PRIVATE drawbar_cli PkgConfig::CMOCKA)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "DRAWBAR_EXE=$<TARGET_FILE:drawbar_exe>;DRAWBAR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # Allocation-failure injection: test_failure_paths wraps malloc, calloc and
  # realloc of everything linked statically into it (see the test).
  if(TARGET test_failure_paths)
    target_link_options(test_failure_paths PRIVATE
      "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc")
  endif()
  # Data-driven CLI tests: one case per file under tests/cli/ (see tests/cli/README.md).
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/run_cli_cases.sh)
    if(TARGET drawbar_exe)
    add_test(NAME plot_smoke COMMAND bash ${PROJECT_SOURCE_DIR}/tests/plot_smoke.sh $<TARGET_FILE:drawbar_exe>)
    add_test(NAME cli_cases COMMAND bash ${PROJECT_SOURCE_DIR}/tests/run_cli_cases.sh
             $<TARGET_FILE:drawbar_exe> ${PROJECT_SOURCE_DIR}/tests/cli)
    endif()
  endif()
endif()
