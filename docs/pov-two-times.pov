// A POV-Ray scene of one's own (camera, light, floor) with two spheres
// textured from ONE texanim include at two times: the flame preset at
// ntime 0.25 on the left, 0.75 on the right (texanim(1), EXAMPLES;
// tests/povinc.sh renders it). To render it:
//   texanim emit --backend pov --snippet flame -o .
//   povray +Ipov-two-times.pov +W640 +H320 +FN16 File_Gamma=1.0
// The include's colours are linear, hence assumed_gamma 1.0; File_Gamma=1.0
// writes them linear too (leave it out for an sRGB PNG to look at).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "flame.inc"
camera { perspective location <0, 0.6, -6> look_at <0, 0, 0> angle 42
         right x * image_width / image_height }
light_source { <-5, 7, -8> color rgb 1 }
background { rgb <0.02, 0.02, 0.05> }
plane { y, -1 pigment { checker rgb 0.25 rgb 0.6 } finish { ambient 0.2 diffuse 0.8 } }
// the flame is made for x and y in [-1, 1]: the unit sphere shows it
sphere { 0, 1 texture { pigment { flame_pigment(0.25) } finish { ambient 0.4 diffuse 0.6 } }
         translate -1.15 * x }
sphere { 0, 1 texture { pigment { flame_pigment(0.75) } finish { ambient 0.4 diffuse 0.6 } }
         translate 1.15 * x }
