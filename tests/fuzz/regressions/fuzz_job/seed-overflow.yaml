name: x
space: {map: m.ppm, dimension: 2}
seed: 99999999999999999999999
