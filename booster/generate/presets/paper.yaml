# The paper's generator: Depth Anything V2 for D_mono, random scaling, EA + Stable Diffusion inpainting.
# Needs the two models (hub ids below, or local directories saved with save_pretrained) and a GPU.
depth:
  backend: depth_anything
  model: depth-anything/Depth-Anything-V2-Small-hf
  short_side: 518
  workers: 1
inpaint:
  method: sd
  workers: 1
  sd:
    model: stabilityai/stable-diffusion-2-inpainting
    steps: 25
    guidance: 7.5
ea: true
tau: 1.0
ea_width: 3
dmin: 0.02
dmax: 0.15
unit: width
seed: 0
shard_size: 64
