# The same run with the package path in the scenario (relative to this file): its video needs no
# --package-path (tests/app/CMakeLists.txt).
name: mesh_visuals_with_package_paths
model: ../urdf/mesh_visuals.urdf
package_paths: [../meshes/packages]
duration: 0.3
seed: 1
initial_state: {theta: 0.1}
controller: {type: lqr}
outputs: {video: {width: 160, height: 120, fps: 10}}
