model: pendulum-lever
description: a bar held horizontal by a rotational spring at its pivot (statics test)
parts:
  - file: parts/pendulum.yaml
