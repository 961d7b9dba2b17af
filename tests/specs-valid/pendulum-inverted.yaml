model: pendulum-inverted
description: an inverted pendulum on a rotational spring (statics test)
parts:
  - file: parts/pendulum.yaml
    set: {cg_x: 0, cg_z: 500, k_rot: 30}
