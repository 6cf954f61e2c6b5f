# Only in the sanitizer tree: a program that leaks on purpose must be reported, so that no option
# of the sanitizer run (the Makefile's SANITIZER_ENV) can turn leak detection off unnoticed.
add_executable(leaks_on_purpose leaks_on_purpose.cpp)
add_test(NAME sanitizer_reports_a_leak COMMAND leaks_on_purpose)
set_tests_properties(sanitizer_reports_a_leak PROPERTIES
  PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks"
  COST ${IGSTUDIO_TEST_COST_QUICK})
