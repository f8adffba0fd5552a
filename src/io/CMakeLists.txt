# The git revision is read at configure time; "unknown" outside a git checkout.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE CARTPOLE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CARTPOLE_GIT_REVISION)
  set(CARTPOLE_GIT_REVISION "unknown")
endif()
configure_file(build_info.h.in ${PROJECT_BINARY_DIR}/generated/src/io/build_info.h @ONLY)

# SHA-256 of the files a run directory carries (file_digest.cc), through OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

cartpole_add_library(io
  SOURCES atomic_file.cc child_process.cc directory_lock.cc file_digest.cc json_file.cc model_conventions_json.cc
          run_model_files.cc run_report.cc run_video_record.cc telemetry_csv.cc
  PUBLIC cartpole::metrics cartpole::model nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto)
target_include_directories(cartpole_io PRIVATE ${PROJECT_BINARY_DIR}/generated)
