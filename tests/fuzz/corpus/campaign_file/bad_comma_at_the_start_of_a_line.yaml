# Found by fuzzing (campaign_file_fuzz): a comma at the start of the file made yaml-cpp 0.7 return
# empty documents forever (YAML::LoadAll), allocating until libFuzzer stopped it at 2 GB.
, A 3 x 2 grid with 4 random draws per point
base: short_lqr_scenario.yaml
seed: 1
