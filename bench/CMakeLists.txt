# Benchmarks print their numbers as ratios against a baseline measured in the same run.
add_executable(plant_step_bench plant_step_bench.cc)
target_link_libraries(plant_step_bench PRIVATE cartpole::plant benchmark::benchmark cartpole_warnings)
target_compile_definitions(plant_step_bench PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Not a timing benchmark: the accuracy table of the Bullet integrators against the closed form.
add_executable(plant_accuracy_table plant_accuracy_table.cc)
target_link_libraries(plant_accuracy_table PRIVATE cartpole::plant cartpole_warnings)
target_compile_definitions(plant_accuracy_table PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Video generation of paper case 2 against piping raw frames into the ffmpeg CLI (MuJoCo's
# sample/record.cc method), and peak memory of a 60 s video against a 10 s one.
if(CARTPOLE_WITH_RENDER)
  add_executable(video_bench video_bench.cc)
  target_link_libraries(video_bench PRIVATE cartpole::render cartpole::run cartpole_warnings)
  target_compile_definitions(video_bench PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The closed loop (sensors + controller + disturbances + tape) against raw Bullet stepping, and the
# real-time factor of paper case 2 end to end.
add_executable(closed_loop_bench closed_loop_bench.cc)
target_link_libraries(closed_loop_bench PRIVATE cartpole::run benchmark::benchmark cartpole_warnings)
target_compile_definitions(closed_loop_bench PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Campaigns: per-run overhead of run_campaign over the simulator's own run cost, 2 workers vs 1,
# peak memory of 50 vs 200 runs, and runs/s of the 1,000-run Monte Carlo of paper case 1.
add_executable(campaign_bench campaign_bench.cc)
target_link_libraries(campaign_bench PRIVATE cartpole::campaign cartpole_warnings)
target_compile_definitions(campaign_bench PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Soak: peak memory of a 1 h (and with --full a 24 h) noisy, disturbed run with telemetry, each a
# child `cartpole run`, against a 1-minute run: flat once the tape streams.
add_executable(soak_bench soak_bench.cc)
target_link_libraries(soak_bench PRIVATE cartpole_warnings)
target_compile_definitions(soak_bench PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(soak_bench cartpole)
# The benchmarks time the library's insides (plants, the loop, the campaign database), whose
# headers are private: they are reached from the repository top, as the tests reach them.
foreach(bench plant_step_bench plant_accuracy_table closed_loop_bench campaign_bench)
  target_include_directories(${bench} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
if(TARGET video_bench)
  target_include_directories(video_bench PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# System identification (issue 21): `cartpole identify` on a 20 s, 1 kHz simulated rig, 8
# parameters on one core (target <= 10 s), and with --seeds N its accuracy over noise seeds.
add_executable(identify_bench identify_bench.cc)
target_link_libraries(identify_bench PRIVATE cartpole::identify cartpole::run cartpole_warnings)
target_compile_definitions(identify_bench PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(identify_bench PRIVATE ${PROJECT_SOURCE_DIR})
