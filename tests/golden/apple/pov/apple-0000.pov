// texanim scene for POV-Ray 3.7: a perspective view of the sphere at 64 x 64 pixels, lit.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: a texture for POV-Ray 3.7 (exact noise)
// time folded: the frame at t = 0 whatever T is
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it on a sphere of radius 1 at the origin, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with apple__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   apple_pigment(T): macro, the colour as a pigment:
//       pigment { apple_pigment(0.5) }
//   apple_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { apple_transmit(0.5) }
//   apple_normal(T): macro, the value as bumps:
//       normal { apple_normal(0.5) 0.5 }
//   apple_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { apple_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   apple_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = apple_function(0.5, 0);
//   apple_value(x, y, z), apple_r(x, y, z),
//   apple_g(x, y, z), apple_b(x, y, z): those functions at the time when the
//       file is included: any (the texture does not change)
//   apple__inc: declared by the file, which may be included more than once
// (Earlier includes declared apple_pigment and apple_normal as objects at the
// ntime when the file was included; write apple_pigment(ntime) for those now.)
// Media: density { apple_pigment(T) } fails (a density is not a pigment); use
// apple_density(T) or the value under a colour map of one's own:
//   #declare F = apple_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (apple__inc)
#declare apple__inc = 1;
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare apple__c71 = function(apple__a1, apple__a2, apple__a3) {
  ((apple__a1+(apple__a2*(apple__a3-apple__a1)))*0.96)
}
#declare apple__c70 = function(apple__a1, apple__a2, apple__a3, apple__a4, apple__a5, apple__a6) {
  apple__c71((apple__a2+(apple__a3*(apple__a4-apple__a2))),
  (((apple__a1*apple__a1)*apple__a1)*((apple__a1*((apple__a1*6)-15))+10)),
  (apple__a5+(apple__a3*(apple__a6-apple__a5))))
}
#declare apple__c69 = function(apple__a1, apple__a2, apple__a3, apple__a4, apple__a5, apple__a6, apple__a7, apple__a8,
    apple__a9, apple__a10, apple__a11) {
  apple__c70(apple__a2,
  (apple__a3+(apple__a4*(apple__a5-apple__a3))),
  (((apple__a1*apple__a1)*apple__a1)*((apple__a1*((apple__a1*6)-15))+10)),
  (apple__a6+(apple__a4*(apple__a7-apple__a6))),
  (apple__a8+(apple__a4*(apple__a9-apple__a8))),
  (apple__a10+(apple__a4*(apple__a11-apple__a10))))
}
#declare apple__c68 = function(apple__a1, apple__a2, apple__a3, apple__a4, apple__a5, apple__a6, apple__a7, apple__a8,
    apple__a9, apple__a10, apple__a11, apple__a12, apple__a13, apple__a14) {
  apple__c69(apple__a3,
  apple__a4,
  select((apple__a1-8),select((apple__a1-4),select((apple__a1-2),select((apple__a1-1),(apple__a2+apple__a3),
      (apple__a3-apple__a2)),select((apple__a1-3),(apple__a2-apple__a3),((-apple__a2)-apple__a3))),select((apple__a1-6),
      select((apple__a1-5),(apple__a2+apple__a4),(apple__a4-apple__a2)),select((apple__a1-7),(apple__a2-apple__a4),
      ((-apple__a2)-apple__a4)))),select((apple__a1-12),select((apple__a1-10),select((apple__a1-9),
      (apple__a3+apple__a4),(apple__a4-apple__a3)),select((apple__a1-11),(apple__a3-apple__a4),
      ((-apple__a3)-apple__a4))),select((apple__a1-14),select((apple__a1-13),(apple__a2+apple__a3),
      (apple__a4-apple__a3)),select((apple__a1-15),(apple__a3-apple__a2),((-apple__a3)-apple__a4))))),
  (((apple__a2*apple__a2)*apple__a2)*((apple__a2*((apple__a2*6)-15))+10)),
  select((apple__a5-8),select((apple__a5-4),select((apple__a5-2),select((apple__a5-1),(apple__a6+apple__a3),
      (apple__a3-apple__a6)),select((apple__a5-3),(apple__a6-apple__a3),((-apple__a6)-apple__a3))),select((apple__a5-6),
      select((apple__a5-5),(apple__a6+apple__a4),(apple__a4-apple__a6)),select((apple__a5-7),(apple__a6-apple__a4),
      ((-apple__a6)-apple__a4)))),select((apple__a5-12),select((apple__a5-10),select((apple__a5-9),
      (apple__a3+apple__a4),(apple__a4-apple__a3)),select((apple__a5-11),(apple__a3-apple__a4),
      ((-apple__a3)-apple__a4))),select((apple__a5-14),select((apple__a5-13),(apple__a6+apple__a3),
      (apple__a4-apple__a3)),select((apple__a5-15),(apple__a3-apple__a6),((-apple__a3)-apple__a4))))),
  select((apple__a7-8),select((apple__a7-4),select((apple__a7-2),select((apple__a7-1),(apple__a2+apple__a8),
      (apple__a8-apple__a2)),select((apple__a7-3),(apple__a2-apple__a8),((-apple__a2)-apple__a8))),select((apple__a7-6),
      select((apple__a7-5),(apple__a2+apple__a4),(apple__a4-apple__a2)),select((apple__a7-7),(apple__a2-apple__a4),
      ((-apple__a2)-apple__a4)))),select((apple__a7-12),select((apple__a7-10),select((apple__a7-9),
      (apple__a8+apple__a4),(apple__a4-apple__a8)),select((apple__a7-11),(apple__a8-apple__a4),
      ((-apple__a8)-apple__a4))),select((apple__a7-14),select((apple__a7-13),(apple__a2+apple__a8),
      (apple__a4-apple__a8)),select((apple__a7-15),(apple__a8-apple__a2),((-apple__a8)-apple__a4))))),
  select((apple__a9-8),select((apple__a9-4),select((apple__a9-2),select((apple__a9-1),(apple__a6+apple__a8),
      (apple__a8-apple__a6)),select((apple__a9-3),(apple__a6-apple__a8),((-apple__a6)-apple__a8))),select((apple__a9-6),
      select((apple__a9-5),(apple__a6+apple__a4),(apple__a4-apple__a6)),select((apple__a9-7),(apple__a6-apple__a4),
      ((-apple__a6)-apple__a4)))),select((apple__a9-12),select((apple__a9-10),select((apple__a9-9),
      (apple__a8+apple__a4),(apple__a4-apple__a8)),select((apple__a9-11),(apple__a8-apple__a4),
      ((-apple__a8)-apple__a4))),select((apple__a9-14),select((apple__a9-13),(apple__a6+apple__a8),
      (apple__a4-apple__a8)),select((apple__a9-15),(apple__a8-apple__a6),((-apple__a8)-apple__a4))))),
  select((apple__a10-8),select((apple__a10-4),select((apple__a10-2),select((apple__a10-1),(apple__a2+apple__a3),
      (apple__a3-apple__a2)),select((apple__a10-3),(apple__a2-apple__a3),((-apple__a2)-apple__a3))),
      select((apple__a10-6),select((apple__a10-5),(apple__a2+apple__a11),(apple__a11-apple__a2)),select((apple__a10-7),
      (apple__a2-apple__a11),((-apple__a2)-apple__a11)))),select((apple__a10-12),select((apple__a10-10),
      select((apple__a10-9),(apple__a3+apple__a11),(apple__a11-apple__a3)),select((apple__a10-11),
      (apple__a3-apple__a11),((-apple__a3)-apple__a11))),select((apple__a10-14),select((apple__a10-13),
      (apple__a2+apple__a3),(apple__a11-apple__a3)),select((apple__a10-15),(apple__a3-apple__a2),
      ((-apple__a3)-apple__a11))))),
  select((apple__a12-8),select((apple__a12-4),select((apple__a12-2),select((apple__a12-1),(apple__a6+apple__a3),
      (apple__a3-apple__a6)),select((apple__a12-3),(apple__a6-apple__a3),((-apple__a6)-apple__a3))),
      select((apple__a12-6),select((apple__a12-5),(apple__a6+apple__a11),(apple__a11-apple__a6)),select((apple__a12-7),
      (apple__a6-apple__a11),((-apple__a6)-apple__a11)))),select((apple__a12-12),select((apple__a12-10),
      select((apple__a12-9),(apple__a3+apple__a11),(apple__a11-apple__a3)),select((apple__a12-11),
      (apple__a3-apple__a11),((-apple__a3)-apple__a11))),select((apple__a12-14),select((apple__a12-13),
      (apple__a6+apple__a3),(apple__a11-apple__a3)),select((apple__a12-15),(apple__a3-apple__a6),
      ((-apple__a3)-apple__a11))))),
  select((apple__a13-8),select((apple__a13-4),select((apple__a13-2),select((apple__a13-1),(apple__a2+apple__a8),
      (apple__a8-apple__a2)),select((apple__a13-3),(apple__a2-apple__a8),((-apple__a2)-apple__a8))),
      select((apple__a13-6),select((apple__a13-5),(apple__a2+apple__a11),(apple__a11-apple__a2)),select((apple__a13-7),
      (apple__a2-apple__a11),((-apple__a2)-apple__a11)))),select((apple__a13-12),select((apple__a13-10),
      select((apple__a13-9),(apple__a8+apple__a11),(apple__a11-apple__a8)),select((apple__a13-11),
      (apple__a8-apple__a11),((-apple__a8)-apple__a11))),select((apple__a13-14),select((apple__a13-13),
      (apple__a2+apple__a8),(apple__a11-apple__a8)),select((apple__a13-15),(apple__a8-apple__a2),
      ((-apple__a8)-apple__a11))))),
  select((apple__a14-8),select((apple__a14-4),select((apple__a14-2),select((apple__a14-1),(apple__a6+apple__a8),
      (apple__a8-apple__a6)),select((apple__a14-3),(apple__a6-apple__a8),((-apple__a6)-apple__a8))),
      select((apple__a14-6),select((apple__a14-5),(apple__a6+apple__a11),(apple__a11-apple__a6)),select((apple__a14-7),
      (apple__a6-apple__a11),((-apple__a6)-apple__a11)))),select((apple__a14-12),select((apple__a14-10),
      select((apple__a14-9),(apple__a8+apple__a11),(apple__a11-apple__a8)),select((apple__a14-11),
      (apple__a8-apple__a11),((-apple__a8)-apple__a11))),select((apple__a14-14),select((apple__a14-13),
      (apple__a6+apple__a8),(apple__a11-apple__a8)),select((apple__a14-15),(apple__a8-apple__a6),
      ((-apple__a8)-apple__a11))))))
}
#declare apple__c67 = function(apple__a1, apple__a2, apple__a3, apple__a4, apple__a5, apple__a6, apple__a7) {
  apple__c68(mod(mod((((apple__a1*34)+10)*apple__a1),289),16),
  apple__a2,
  apple__a3,
  apple__a4,
  mod(mod((((apple__a5*34)+10)*apple__a5),289),16),
  (apple__a2-1),
  mod(mod((((apple__a6*34)+10)*apple__a6),289),16),
  (apple__a3-1),
  mod(mod((((apple__a7*34)+10)*apple__a7),289),16),
  mod(mod((((apple__a1*34)+44)*(apple__a1+1)),289),16),
  (apple__a4-1),
  mod(mod((((apple__a5*34)+44)*(apple__a5+1)),289),16),
  mod(mod((((apple__a6*34)+44)*(apple__a6+1)),289),16),
  mod(mod((((apple__a7*34)+44)*(apple__a7+1)),289),16))
}
#declare apple__c66 = function(apple__a1, apple__a2, apple__a3, apple__a4, apple__a5, apple__a6) {
  apple__c67((mod((((apple__a1*34)+10)*apple__a1),289)+apple__a2),
  apple__a3,
  apple__a4,
  apple__a5,
  (mod((((apple__a6*34)+10)*apple__a6),289)+apple__a2),
  (mod((((apple__a1*34)+44)*(apple__a1+1)),289)+apple__a2),
  (mod((((apple__a6*34)+44)*(apple__a6+1)),289)+apple__a2))
}
#declare apple__c65 = function(apple__a1, apple__a2, apple__a3, apple__a4, apple__a5, apple__a6) {
  apple__c66((mod((((apple__a1*34)+10)*apple__a1),289)+apple__a2),
  apple__a3,
  apple__a4,
  apple__a5,
  apple__a6,
  (mod((((apple__a1*34)+44)*(apple__a1+1)),289)+apple__a2))
}
#declare apple__sn0 = function(apple__a1, apple__a2, apple__a3, apple__a4) {
  apple__c65(mod((floor(apple__a1)+apple__a4),289),
  mod((floor(apple__a2)+apple__a4),289),
  mod((floor(apple__a3)+apple__a4),289),
  (apple__a1-floor(apple__a1)),
  (apple__a2-floor(apple__a2)),
  (apple__a3-floor(apple__a3)))
}
// the texture at time apple__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro apple__at(apple__t, apple__k)
// texture value
#local apple__c72 = function(apple__a1, apple__a2, apple__a3, apple__a4, apple__a5, apple__a6) {
  ((((((((apple__sn0(apple__a2,apple__a4,apple__a5,0)+(apple__sn0((apple__a2*2),(apple__a4*2),(apple__a5*2),
      1)*0.5))+(apple__sn0((apple__a2*4),(apple__a4*4),(apple__a5*4),2)*0.25))+(apple__sn0((apple__a2*8),(apple__a4*8),
      (apple__a5*8),3)*0.125))+(apple__sn0((apple__a2*16),(apple__a4*16),(apple__a5*16),
      4)*0.0625))*0.6)+0.5)+(((sin(min(max(((apple__a3+((((abs(apple__sn0((apple__a1*3),(apple__a3*3),apple__a6,
      0))+(abs(apple__sn0(((apple__a1*3)*2),((apple__a3*3)*2),(apple__a6*2),1))*0.5))+(abs(apple__sn0(((apple__a1*3)*4),
      ((apple__a3*3)*4),(apple__a6*4),2))*0.25))+(abs(apple__sn0(((apple__a1*3)*8),((apple__a3*3)*8),(apple__a6*8),
      3))*0.125))*0.3))*14),(-1e+15)),1e+15))*0.5)+0.5)*0.3))*0.77)
}
#local apple__value = function(x, y, z) {
  apple__c72(x,
  ((x*2.5)+0.5),
  y,
  ((y*2.5)+0.2),
  ((z*2.5)+0.37),
  ((z*3)+0.11))
}
// colour channel
#local apple__c75 = function(apple__a1, apple__a2) {
  select((apple__a2-1),(((apple__a1-apple__a2)*0.15)+0.15),select((apple__a2-2),
      (((apple__a1-apple__a2)*0.15000000000000002)+0.3),(((apple__a1-apple__a2)*0.14999999999999997)+0.45)))
}
#local apple__c74 = function(apple__a1) {
  apple__c75(apple__a1,
  min(floor(apple__a1),2))
}
#local apple__c73 = function(apple__a1) {
  apple__c74((min(max(apple__a1,0),1)*3))
}
#local apple__r = function(x, y, z) {
  apple__c73(apple__value(x,y,z))
}
// colour channel
#local apple__c78 = function(apple__a1, apple__a2) {
  select((apple__a2-1),(((apple__a1-apple__a2)*0.20000000000000007)+0.35),select((apple__a2-2),
      (((apple__a1-apple__a2)*0.1499999999999999)+0.55),(((apple__a1-apple__a2)*0.10000000000000009)+0.7)))
}
#local apple__c77 = function(apple__a1) {
  apple__c78(apple__a1,
  min(floor(apple__a1),2))
}
#local apple__c76 = function(apple__a1) {
  apple__c77((min(max(apple__a1,0),1)*3))
}
#local apple__g = function(x, y, z) {
  apple__c76(apple__value(x,y,z))
}
// colour channel
#local apple__c81 = function(apple__a1, apple__a2) {
  select((apple__a2-1),(((apple__a1-apple__a2)*0.05)+0.05),select((apple__a2-2),
      (((apple__a1-apple__a2)*0.04999999999999999)+0.1),(((apple__a1-apple__a2)*0.15)+0.15)))
}
#local apple__c80 = function(apple__a1) {
  apple__c81(apple__a1,
  min(floor(apple__a1),2))
}
#local apple__c79 = function(apple__a1) {
  apple__c80((min(max(apple__a1,0),1)*3))
}
#local apple__b = function(x, y, z) {
  apple__c79(apple__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (apple__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, apple__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, apple__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, apple__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, apple__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, apple__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, apple__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, apple__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, apple__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, apple__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, apple__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, apple__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (apple__fn) #undef apple__fn #end
  #declare apple__fn = function(x, y, z) { apple__value(x, y, z) }
#break
#case (5)
  #ifdef (apple__fn) #undef apple__fn #end
  #declare apple__fn = function(x, y, z) { apple__r(x, y, z) }
#break
#case (6)
  #ifdef (apple__fn) #undef apple__fn #end
  #declare apple__fn = function(x, y, z) { apple__g(x, y, z) }
#break
#case (7)
  #ifdef (apple__fn) #undef apple__fn #end
  #declare apple__fn = function(x, y, z) { apple__b(x, y, z) }
#break
#case (8)
  #declare apple_value = function(x, y, z) { apple__value(x, y, z) }
  #declare apple_r = function(x, y, z) { apple__r(x, y, z) }
  #declare apple_g = function(x, y, z) { apple__g(x, y, z) }
  #declare apple_b = function(x, y, z) { apple__b(x, y, z) }
#break
#end
#end
#macro apple_pigment(apple__t) apple__at(apple__t, 0) #end
#macro apple_normal(apple__t) apple__at(apple__t, 1) #end
#macro apple_transmit(apple__t) apple__at(apple__t, 2) #end
#macro apple_density(apple__t) apple__at(apple__t, 3) #end
#macro apple_function(apple__t, apple__c)
  #if (apple__c < 0 | apple__c > 3 | apple__c != int(apple__c))
    #error "apple_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  apple__at(apple__t, 4 + apple__c)
  function(x, y, z) { apple__fn(x, y, z) }
#end
// the functions at the time the file is included
apple__at(0, 8)
#end
background { rgb <0, 0, 0> }
camera {
  perspective
  location <0, 0, 4>
  direction <0, 0, -1>
  right <0.630597577757967, 0, 0>
  up <0, 0.630597577757967, 0>
}
light_source {
  <(-512), 512, 768>
  color rgb 1
  parallel
  point_at <0, 0, 0>
  shadowless
}
sphere {
  <0, 0, 0>, 1
  texture {
    pigment { apple_pigment(0) }
    finish { ambient 0.2 diffuse 0.8 brilliance 1 specular 0 phong 0 }
  }
}
