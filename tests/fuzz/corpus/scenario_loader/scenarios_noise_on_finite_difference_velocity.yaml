model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
sensors:
  theta_dot: {source: finite_difference, noise_std: 0.01}
