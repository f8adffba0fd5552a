# Defect: a model path with a component longer than the file system allows (NAME_MAX, 255
# bytes). Expected: exit 1, "...: key 'model': ... File name too long"; found: an uncaught
# std::filesystem::filesystem_error from is_regular_file (abort, exit 134). Found by
# tests/fuzz/scenario_loader_fuzz; the same path through --set model=... crashes the same way.
model: ../../../models/xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.urdf
duration: 0.1
seed: 1
controller: {type: pd}
