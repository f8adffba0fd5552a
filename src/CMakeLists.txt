# The data types every part reads (signals, schedules, the tape, run results, errors): no
# dependencies at all, so metrics, I/O, plots and the renderer need no engine to read them.
cartpole_add_library(core SOURCES core/did_you_mean.cc core/input_file.cc core/run_result.cc core/schedule.cc core/shell_words.cc core/tape.cc core/utf8.cc core/video_settings.cc)

add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(plant)
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(metrics)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(campaign)
add_subdirectory(check)
if(CARTPOLE_WITH_PLOTS)
  add_subdirectory(plot)
endif()
add_subdirectory(report)
add_subdirectory(app)
