# Validation campaigns: a campaign file, the distributions its random axes draw from (a registry,
# one file each in distributions/), the pure run plan, the SQLite results database, the runner
# (worker threads or worker processes) and the summary (include/cartpole/campaign/).
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
cartpole_add_library(campaign
  SOURCES campaign_file.cc campaign_inputs.cc distribution_registry.cc run_plan.cc campaign_database.cc
          stored_axis_value.cc run_verdict.cc campaign_merge.cc campaign_runner.cc run_executor.cc worker_process.cc
          worker_protocol.cc campaign_worker.cc campaign_summary.cc search_axis.cc campaign_search_table.cc
          search_runner.cc search_summary.cc slurm_submission.cc
          distributions/builtin_distributions.cc distributions/uniform.cc distributions/normal.cc
          distributions/lognormal.cc distributions/choice.cc
  PUBLIC cartpole::run cartpole::config nlohmann_json::nlohmann_json
  PRIVATE SQLite::SQLite3 Threads::Threads)
