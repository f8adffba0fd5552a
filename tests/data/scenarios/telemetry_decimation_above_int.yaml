model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
outputs: {telemetry_decimation: 4294967297}
