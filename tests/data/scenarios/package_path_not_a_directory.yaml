model: ../../../models/cartpole.urdf
package_paths: [no_such_directory]
duration: 1
seed: 1
controller: {type: pd}
