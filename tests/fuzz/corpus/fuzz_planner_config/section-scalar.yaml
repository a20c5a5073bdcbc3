name: x
sampler: roi_fibonacci
information_gain: attention
map:
  mo
