# Runs with nothing downloaded: procedural single views (booster generate --procedural N) or image
# folders with sibling <name>.depth.npy files; classical inpainting.
depth: given        # shorthand of depth: {backend: given}
inpaint: telea      # shorthand of inpaint: {method: telea}
ea: true
tau: 1.0
ea_width: 3
dmin: 0.03
dmax: 0.12
unit: width
seed: 0
shard_size: 32
batch_size: 2
cpus_per_worker: 0.25
