model: tilting-plate
description: a box on a tilting plate (statics test of every line kind)
parts:
  - file: parts/tilting-plate.yaml
