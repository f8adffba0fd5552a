# A short balancing run on a model whose pole is a package:// mesh: its video needs
# `--package-path tests/data/meshes/packages` (tests/app/CMakeLists.txt runs it with and without).
name: mesh_visuals_in_a_package
model: ../urdf/mesh_visuals.urdf
duration: 0.3
seed: 1
initial_state: {theta: 0.1}
controller: {type: lqr}
outputs: {video: {width: 160, height: 120, fps: 10}}
