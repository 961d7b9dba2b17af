model: tipping-box
description: no static equilibrium under gravity (statics test)
parts:
  - file: parts/tipping-box.yaml
