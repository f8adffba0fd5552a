# Found by fuzzing (campaign_file_fuzz): a comma at the start of the file made yaml-cpp 0.7 return
# empty documents forever, until memory ran out.
, a comment that lost its hash
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
