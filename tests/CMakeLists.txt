# Unit tests: every tests/unit/test_NAME.c is one executable and one ctest test `unit.NAME`.
file(GLOB ADMRUN_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.c)
foreach(src ${ADMRUN_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "" short ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE admrun_core)
  add_test(NAME unit.${short} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(unit.${short} PROPERTIES LABELS unit
    ENVIRONMENT "ADMRUN_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endforeach()

# Deck and command-line tests are shell scripts in tests/cli/ (one ctest test each).
file(GLOB ADMRUN_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${ADMRUN_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:admrun> ${CMAKE_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  if(name MATCHES "long")      # left out of the sanitizer run, as the long deck checks
    set_tests_properties(cli.${name} PROPERTIES LABELS "cli;long")
  else()
    set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  endif()
endforeach()

# Deck tests: every tests/decks/check_NAME.c is a program that runs admrun on a deck and checks
# its output against an independent reference (closed form, published table, conservation law).
# It is called as `check_NAME PATH/TO/admrun SOURCE_DIR WORK_DIR`.  Long ones carry `long` in
# their name and are left out of the sanitizer build.
file(GLOB ADMRUN_DECK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/decks/check_*.c)
foreach(src ${ADMRUN_DECK_TESTS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^check_" "" short ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE admrun_core)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/deck-output/${short})
  add_test(NAME deck.${short} COMMAND ${name} $<TARGET_FILE:admrun> ${CMAKE_SOURCE_DIR} ${work}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  if(short MATCHES "long")
    set_tests_properties(deck.${short} PROPERTIES LABELS "deck;long")
  else()
    set_tests_properties(deck.${short} PROPERTIES LABELS deck)
  endif()
endforeach()

# The user-subroutine library of the tests (tests/usersub/libtestsub.c), dlopened by admrun:
# found through ADMRUN_PATH (ROUTINE=testsub::name) and ADMRUN_USER_LIB (default names).
add_library(testsub MODULE usersub/libtestsub.c)
target_include_directories(testsub PRIVATE ${CMAKE_SOURCE_DIR}/include)
set_target_properties(testsub PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/usersub)
# The same convention from a real FORTRAN compiler, when there is one (deck.usersub_fortran
# reports "skipped" otherwise); not in the instrumented builds, whose C flags (libFuzzer's)
# gfortran would not take.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER AND NOT ADMRUN_FUZZ AND NOT ADMRUN_SANITIZE)
  enable_language(Fortran)
  add_library(testsubf MODULE usersub/libtestsubf.f)
  target_compile_options(testsubf PRIVATE -Wno-unused-dummy-argument -Wno-compare-reals)
  set_target_properties(testsubf PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/usersub)
endif()
foreach(t deck.usersub deck.usersub_fortran cli.usersub cli.usersub_states cli.usersub_gse)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77)
    set_tests_properties(${t} PROPERTIES ENVIRONMENT
      "ADMRUN_PATH=${CMAKE_CURRENT_BINARY_DIR}/usersub;ADMRUN_USER_LIB=${CMAKE_CURRENT_BINARY_DIR}/usersub/libtestsub.so")
  endif()
endforeach()

# Fuzz targets (libFuzzer) are built only in the fuzz build folder.
if(ADMRUN_FUZZ)
  file(GLOB ADMRUN_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.c)
  foreach(src ${ADMRUN_FUZZ_TARGETS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE admrun_core)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The instrumented builds run as tests of the optimised build, each in its own folder, so the
# README's single ctest command covers them.
if(ADMRUN_NESTED_CHECKS AND NOT ADMRUN_SANITIZE AND NOT ADMRUN_FUZZ)
  add_test(NAME sanitizers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_sanitized.sh ${CMAKE_SOURCE_DIR})
  set_tests_properties(sanitizers PROPERTIES LABELS instrumented TIMEOUT 1500)
  add_test(NAME fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz PROPERTIES LABELS instrumented TIMEOUT 900)
endif()
