cartpole_add_test(NAME golden_test SOURCES golden_test.cc LIBS cartpole::check LABELS check)
cartpole_add_test(NAME golden_check_test SOURCES golden_check_test.cc LIBS cartpole::check LABELS check)
cartpole_add_test(NAME golden_update_test SOURCES golden_update_test.cc LIBS cartpole::check LABELS check)
cartpole_add_test(NAME junit_xml_test SOURCES junit_xml_test.cc LIBS cartpole::check tinyxml2::tinyxml2 LABELS check)

# The goldens catalogue (tests/data/goldens/, each named after its defect): `cartpole check` exits 1
# with the message (tests/app/expect_refusal.cmake checks exit code and stderr).
function(cartpole_add_bad_golden name message)
  add_test(NAME check.bad_golden.${name}
    COMMAND ${CMAKE_COMMAND} -DCARTPOLE=$<TARGET_FILE:cartpole>
      "-DARGS=check tests/data/goldens --golden tests/data/goldens/${name}.json" "-DMESSAGE=${message}"
      -P ${PROJECT_SOURCE_DIR}/tests/app/expect_refusal.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(check.bad_golden.${name} PROPERTIES LABELS check)
endfunction()
cartpole_add_bad_golden(number_beyond_double_range
  "tests/data/goldens/number_beyond_double_range.json: a number does not fit a double")
