model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
sensors: {x_dot: {source: finite_difference, filter_time_constant: 1.0e300}}
