image: map-walls.pgm
resolution: 0.000000001
origin: [950000, 0, 0]
