cartpole_add_test(NAME golden_test SOURCES golden_test.cc LIBS cartpole::check LABELS check)
cartpole_add_test(NAME golden_check_test SOURCES golden_check_test.cc LIBS cartpole::check LABELS check)
cartpole_add_test(NAME golden_update_test SOURCES golden_update_test.cc LIBS cartpole::check LABELS check)
cartpole_add_test(NAME junit_xml_test SOURCES junit_xml_test.cc LIBS cartpole::check tinyxml2::tinyxml2 LABELS check)
