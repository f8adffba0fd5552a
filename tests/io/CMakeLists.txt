cartpole_add_test(NAME io_test SOURCES child_process_test.cc file_digest_test.cc json_file_test.cc run_model_files_test.cc
  run_video_record_test.cc
  LIBS cartpole::io LABELS unit)
cartpole_add_test(NAME directory_lock_test SOURCES directory_lock_test.cc LIBS cartpole::io LABELS unit)
