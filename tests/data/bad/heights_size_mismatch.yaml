image: good.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
height_image: heights_3x3.pgm
height_scale: 0.01
