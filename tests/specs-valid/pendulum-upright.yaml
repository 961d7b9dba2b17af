model: pendulum-upright
description: an inverted pendulum whose spring holds it (statics test)
gravity: true
parts:
  - file: parts/pendulum.yaml
    set: {cg_x: 0, cg_z: 500, k_rot: 200}
