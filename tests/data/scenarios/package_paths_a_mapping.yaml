model: ../../../models/cartpole.urdf
package_paths: {a: b}
duration: 1
seed: 1
controller: {type: pd}
