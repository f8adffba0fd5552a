# libFuzzer targets, run by scripts/fuzz.sh: configured only with -DCARTPOLE_BUILD_FUZZERS=ON (the
# asan preset) and clang, which the top-level CMakeLists.txt checks and where it instruments every
# cartpole library with -fsanitize=fuzzer-no-link,address,undefined.
function(cartpole_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

cartpole_add_fuzzer(urdf_loader_fuzz cartpole::model)
cartpole_add_fuzzer(scenario_loader_fuzz cartpole::scenario)
cartpole_add_fuzzer(telemetry_reader_fuzz cartpole::io)
cartpole_add_fuzzer(golden_reader_fuzz cartpole::check)
cartpole_add_fuzzer(campaign_file_fuzz cartpole::campaign)
cartpole_add_fuzzer(campaign_database_fuzz cartpole::campaign)
