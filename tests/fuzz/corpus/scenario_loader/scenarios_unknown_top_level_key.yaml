# 'controler' is a typo of 'controller'
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controler: {type: pd}
