model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
---
# a second document: it would be ignored
initial_state: {theta: 0.3}
