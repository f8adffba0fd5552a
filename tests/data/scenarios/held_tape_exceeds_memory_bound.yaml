model: ../../../models/cartpole.urdf
duration: 86400
seed: 1
controller: {type: pd}
outputs: {streaming: never}
