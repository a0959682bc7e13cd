// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: a texture for POV-Ray 3.7 (exact noise)
// time folded: the frame at t = 0.3333333333333333 whatever T is
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it over x in [-1, 1], y in [-1, 1] at z = 0, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with flame__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   flame_pigment(T): macro, the colour as a pigment:
//       pigment { flame_pigment(0.5) }
//   flame_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { flame_transmit(0.5) }
//   flame_normal(T): macro, the value as bumps:
//       normal { flame_normal(0.5) 0.5 }
//   flame_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { flame_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   flame_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = flame_function(0.5, 0);
//   flame_value(x, y, z), flame_r(x, y, z),
//   flame_g(x, y, z), flame_b(x, y, z): those functions at the time when the
//       file is included: any (the texture does not change)
//   flame__inc: declared by the file, which may be included more than once
// (Earlier includes declared flame_pigment and flame_normal as objects at the
// ntime when the file was included; write flame_pigment(ntime) for those now.)
// Media: density { flame_pigment(T) } fails (a density is not a pigment); use
// flame_density(T) or the value under a colour map of one's own:
//   #declare F = flame_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (flame__inc)
#declare flame__inc = 1;
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare flame__c71 = function(flame__a1, flame__a2, flame__a3) {
  ((flame__a1+(flame__a2*(flame__a3-flame__a1)))*0.96)
}
#declare flame__c70 = function(flame__a1, flame__a2, flame__a3, flame__a4, flame__a5, flame__a6) {
  flame__c71((flame__a2+(flame__a3*(flame__a4-flame__a2))),
  (((flame__a1*flame__a1)*flame__a1)*((flame__a1*((flame__a1*6)-15))+10)),
  (flame__a5+(flame__a3*(flame__a6-flame__a5))))
}
#declare flame__c69 = function(flame__a1, flame__a2, flame__a3, flame__a4, flame__a5, flame__a6, flame__a7, flame__a8,
    flame__a9, flame__a10, flame__a11) {
  flame__c70(flame__a2,
  (flame__a3+(flame__a4*(flame__a5-flame__a3))),
  (((flame__a1*flame__a1)*flame__a1)*((flame__a1*((flame__a1*6)-15))+10)),
  (flame__a6+(flame__a4*(flame__a7-flame__a6))),
  (flame__a8+(flame__a4*(flame__a9-flame__a8))),
  (flame__a10+(flame__a4*(flame__a11-flame__a10))))
}
#declare flame__c68 = function(flame__a1, flame__a2, flame__a3, flame__a4, flame__a5, flame__a6, flame__a7, flame__a8,
    flame__a9, flame__a10, flame__a11, flame__a12, flame__a13, flame__a14) {
  flame__c69(flame__a3,
  flame__a4,
  select((flame__a1-8),select((flame__a1-4),select((flame__a1-2),select((flame__a1-1),(flame__a2+flame__a3),
      (flame__a3-flame__a2)),select((flame__a1-3),(flame__a2-flame__a3),((-flame__a2)-flame__a3))),select((flame__a1-6),
      select((flame__a1-5),(flame__a2+flame__a4),(flame__a4-flame__a2)),select((flame__a1-7),(flame__a2-flame__a4),
      ((-flame__a2)-flame__a4)))),select((flame__a1-12),select((flame__a1-10),select((flame__a1-9),
      (flame__a3+flame__a4),(flame__a4-flame__a3)),select((flame__a1-11),(flame__a3-flame__a4),
      ((-flame__a3)-flame__a4))),select((flame__a1-14),select((flame__a1-13),(flame__a2+flame__a3),
      (flame__a4-flame__a3)),select((flame__a1-15),(flame__a3-flame__a2),((-flame__a3)-flame__a4))))),
  (((flame__a2*flame__a2)*flame__a2)*((flame__a2*((flame__a2*6)-15))+10)),
  select((flame__a5-8),select((flame__a5-4),select((flame__a5-2),select((flame__a5-1),(flame__a6+flame__a3),
      (flame__a3-flame__a6)),select((flame__a5-3),(flame__a6-flame__a3),((-flame__a6)-flame__a3))),select((flame__a5-6),
      select((flame__a5-5),(flame__a6+flame__a4),(flame__a4-flame__a6)),select((flame__a5-7),(flame__a6-flame__a4),
      ((-flame__a6)-flame__a4)))),select((flame__a5-12),select((flame__a5-10),select((flame__a5-9),
      (flame__a3+flame__a4),(flame__a4-flame__a3)),select((flame__a5-11),(flame__a3-flame__a4),
      ((-flame__a3)-flame__a4))),select((flame__a5-14),select((flame__a5-13),(flame__a6+flame__a3),
      (flame__a4-flame__a3)),select((flame__a5-15),(flame__a3-flame__a6),((-flame__a3)-flame__a4))))),
  select((flame__a7-8),select((flame__a7-4),select((flame__a7-2),select((flame__a7-1),(flame__a2+flame__a8),
      (flame__a8-flame__a2)),select((flame__a7-3),(flame__a2-flame__a8),((-flame__a2)-flame__a8))),select((flame__a7-6),
      select((flame__a7-5),(flame__a2+flame__a4),(flame__a4-flame__a2)),select((flame__a7-7),(flame__a2-flame__a4),
      ((-flame__a2)-flame__a4)))),select((flame__a7-12),select((flame__a7-10),select((flame__a7-9),
      (flame__a8+flame__a4),(flame__a4-flame__a8)),select((flame__a7-11),(flame__a8-flame__a4),
      ((-flame__a8)-flame__a4))),select((flame__a7-14),select((flame__a7-13),(flame__a2+flame__a8),
      (flame__a4-flame__a8)),select((flame__a7-15),(flame__a8-flame__a2),((-flame__a8)-flame__a4))))),
  select((flame__a9-8),select((flame__a9-4),select((flame__a9-2),select((flame__a9-1),(flame__a6+flame__a8),
      (flame__a8-flame__a6)),select((flame__a9-3),(flame__a6-flame__a8),((-flame__a6)-flame__a8))),select((flame__a9-6),
      select((flame__a9-5),(flame__a6+flame__a4),(flame__a4-flame__a6)),select((flame__a9-7),(flame__a6-flame__a4),
      ((-flame__a6)-flame__a4)))),select((flame__a9-12),select((flame__a9-10),select((flame__a9-9),
      (flame__a8+flame__a4),(flame__a4-flame__a8)),select((flame__a9-11),(flame__a8-flame__a4),
      ((-flame__a8)-flame__a4))),select((flame__a9-14),select((flame__a9-13),(flame__a6+flame__a8),
      (flame__a4-flame__a8)),select((flame__a9-15),(flame__a8-flame__a6),((-flame__a8)-flame__a4))))),
  select((flame__a10-8),select((flame__a10-4),select((flame__a10-2),select((flame__a10-1),(flame__a2+flame__a3),
      (flame__a3-flame__a2)),select((flame__a10-3),(flame__a2-flame__a3),((-flame__a2)-flame__a3))),
      select((flame__a10-6),select((flame__a10-5),(flame__a2+flame__a11),(flame__a11-flame__a2)),select((flame__a10-7),
      (flame__a2-flame__a11),((-flame__a2)-flame__a11)))),select((flame__a10-12),select((flame__a10-10),
      select((flame__a10-9),(flame__a3+flame__a11),(flame__a11-flame__a3)),select((flame__a10-11),
      (flame__a3-flame__a11),((-flame__a3)-flame__a11))),select((flame__a10-14),select((flame__a10-13),
      (flame__a2+flame__a3),(flame__a11-flame__a3)),select((flame__a10-15),(flame__a3-flame__a2),
      ((-flame__a3)-flame__a11))))),
  select((flame__a12-8),select((flame__a12-4),select((flame__a12-2),select((flame__a12-1),(flame__a6+flame__a3),
      (flame__a3-flame__a6)),select((flame__a12-3),(flame__a6-flame__a3),((-flame__a6)-flame__a3))),
      select((flame__a12-6),select((flame__a12-5),(flame__a6+flame__a11),(flame__a11-flame__a6)),select((flame__a12-7),
      (flame__a6-flame__a11),((-flame__a6)-flame__a11)))),select((flame__a12-12),select((flame__a12-10),
      select((flame__a12-9),(flame__a3+flame__a11),(flame__a11-flame__a3)),select((flame__a12-11),
      (flame__a3-flame__a11),((-flame__a3)-flame__a11))),select((flame__a12-14),select((flame__a12-13),
      (flame__a6+flame__a3),(flame__a11-flame__a3)),select((flame__a12-15),(flame__a3-flame__a6),
      ((-flame__a3)-flame__a11))))),
  select((flame__a13-8),select((flame__a13-4),select((flame__a13-2),select((flame__a13-1),(flame__a2+flame__a8),
      (flame__a8-flame__a2)),select((flame__a13-3),(flame__a2-flame__a8),((-flame__a2)-flame__a8))),
      select((flame__a13-6),select((flame__a13-5),(flame__a2+flame__a11),(flame__a11-flame__a2)),select((flame__a13-7),
      (flame__a2-flame__a11),((-flame__a2)-flame__a11)))),select((flame__a13-12),select((flame__a13-10),
      select((flame__a13-9),(flame__a8+flame__a11),(flame__a11-flame__a8)),select((flame__a13-11),
      (flame__a8-flame__a11),((-flame__a8)-flame__a11))),select((flame__a13-14),select((flame__a13-13),
      (flame__a2+flame__a8),(flame__a11-flame__a8)),select((flame__a13-15),(flame__a8-flame__a2),
      ((-flame__a8)-flame__a11))))),
  select((flame__a14-8),select((flame__a14-4),select((flame__a14-2),select((flame__a14-1),(flame__a6+flame__a8),
      (flame__a8-flame__a6)),select((flame__a14-3),(flame__a6-flame__a8),((-flame__a6)-flame__a8))),
      select((flame__a14-6),select((flame__a14-5),(flame__a6+flame__a11),(flame__a11-flame__a6)),select((flame__a14-7),
      (flame__a6-flame__a11),((-flame__a6)-flame__a11)))),select((flame__a14-12),select((flame__a14-10),
      select((flame__a14-9),(flame__a8+flame__a11),(flame__a11-flame__a8)),select((flame__a14-11),
      (flame__a8-flame__a11),((-flame__a8)-flame__a11))),select((flame__a14-14),select((flame__a14-13),
      (flame__a6+flame__a8),(flame__a11-flame__a8)),select((flame__a14-15),(flame__a8-flame__a6),
      ((-flame__a8)-flame__a11))))))
}
#declare flame__c67 = function(flame__a1, flame__a2, flame__a3, flame__a4, flame__a5, flame__a6, flame__a7) {
  flame__c68(mod(mod((((flame__a1*34)+10)*flame__a1),289),16),
  flame__a2,
  flame__a3,
  flame__a4,
  mod(mod((((flame__a5*34)+10)*flame__a5),289),16),
  (flame__a2-1),
  mod(mod((((flame__a6*34)+10)*flame__a6),289),16),
  (flame__a3-1),
  mod(mod((((flame__a7*34)+10)*flame__a7),289),16),
  mod(mod((((flame__a1*34)+44)*(flame__a1+1)),289),16),
  (flame__a4-1),
  mod(mod((((flame__a5*34)+44)*(flame__a5+1)),289),16),
  mod(mod((((flame__a6*34)+44)*(flame__a6+1)),289),16),
  mod(mod((((flame__a7*34)+44)*(flame__a7+1)),289),16))
}
#declare flame__c66 = function(flame__a1, flame__a2, flame__a3, flame__a4, flame__a5, flame__a6) {
  flame__c67((mod((((flame__a1*34)+10)*flame__a1),289)+flame__a2),
  flame__a3,
  flame__a4,
  flame__a5,
  (mod((((flame__a6*34)+10)*flame__a6),289)+flame__a2),
  (mod((((flame__a1*34)+44)*(flame__a1+1)),289)+flame__a2),
  (mod((((flame__a6*34)+44)*(flame__a6+1)),289)+flame__a2))
}
#declare flame__c65 = function(flame__a1, flame__a2, flame__a3, flame__a4, flame__a5, flame__a6) {
  flame__c66((mod((((flame__a1*34)+10)*flame__a1),289)+flame__a2),
  flame__a3,
  flame__a4,
  flame__a5,
  flame__a6,
  (mod((((flame__a1*34)+44)*(flame__a1+1)),289)+flame__a2))
}
#declare flame__sn0 = function(flame__a1, flame__a2, flame__a3, flame__a4) {
  flame__c65(mod((floor(flame__a1)+flame__a4),289),
  mod((floor(flame__a2)+flame__a4),289),
  mod((floor(flame__a3)+flame__a4),289),
  (flame__a1-floor(flame__a1)),
  (flame__a2-floor(flame__a2)),
  (flame__a3-floor(flame__a3)))
}
// the texture at time flame__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro flame__at(flame__t, flame__k)
// texture value
#local flame__c73 = function(flame__a1, flame__a2, flame__a3, flame__a4) {
  min(max((flame__a1-(((((abs(flame__sn0(flame__a2,flame__a3,flame__a4,0))+(abs(flame__sn0((flame__a2*2),(flame__a3*2),
      (flame__a4*2),1))*0.5))+(abs(flame__sn0((flame__a2*4),(flame__a3*4),(flame__a4*4),
      2))*0.25))+(abs(flame__sn0((flame__a2*8),(flame__a3*8),(flame__a4*8),3))*0.125))+(abs(flame__sn0((flame__a2*16),
      (flame__a3*16),(flame__a4*16),4))*0.0625))*0.9)),0),1)
}
#local flame__c72 = function(flame__a1, flame__a2, flame__a3, flame__a4) {
  flame__c73(((1-((flame__a1-(-1))/max(1.9,1.9)))-((flame__a2/max(0.55,0.55))*(flame__a2/max(0.55,0.55)))),
  (((flame__a2-0.04000000000000001)+flame__a4)*3),
  ((((flame__a1-0.5)+flame__a4)*3)*0.5),
  (((flame__a3-2.4492935982947068e-18)+flame__a4)*3))
}
#local flame__value = function(x, y, z) {
  flame__c72(y,
  x,
  z,
  (flame__sn0(((x-0.04000000000000001)*4),((y-0.5)*4),((z-2.4492935982947068e-18)*4),0)*0.05))
}
// colour channel
#local flame__c76 = function(flame__a1, flame__a2) {
  select((flame__a2-2),select((flame__a2-1),
      ((((((flame__a1-flame__a2)*(-0.09999999999999992))+0.27499999999999997)*(flame__a1-flame__a2))+0.175)*(
      flame__a1-flame__a2)),
      (((((((flame__a1-flame__a2)*(-0.25))+0.32499999999999996)*(flame__a1-flame__a2))+0.425)*(
      flame__a1-flame__a2))+0.35)),select((flame__a2-3),
      (((((((flame__a1-flame__a2)*0.09999999999999987)+(-0.2749999999999999))*(flame__a1-flame__a2))+0.325)*(
      flame__a1-flame__a2))+0.85),select((flame__a2-4),
      (((((((flame__a1-flame__a2)*0.07499999999999996)+(-0.1499999999999999))*(
      flame__a1-flame__a2))+0.07500000000000001)*(flame__a1-flame__a2))+1),1)))
}
#local flame__c75 = function(flame__a1) {
  flame__c76(flame__a1,
  min(floor(flame__a1),4))
}
#local flame__c74 = function(flame__a1) {
  flame__c75((min(max(flame__a1,0),1)*5))
}
#local flame__r = function(x, y, z) {
  flame__c74(flame__value(x,y,z))
}
// colour channel
#local flame__c79 = function(flame__a1, flame__a2) {
  select((flame__a2-2),select((flame__a2-1),
      ((((((flame__a1-flame__a2)*0.06)+(-0.049999999999999996))*(flame__a1-flame__a2))+0.01)*(flame__a1-flame__a2)),
      (((((((flame__a1-flame__a2)*0.035)+0.034999999999999976)*(flame__a1-flame__a2))+0.09)*(
      flame__a1-flame__a2))+0.02)),select((flame__a2-3),
      (((((((flame__a1-flame__a2)*(-0.11500000000000005))+0.22000000000000014)*(flame__a1-flame__a2))+0.265)*(
      flame__a1-flame__a2))+0.18),select((flame__a2-4),
      (((((((flame__a1-flame__a2)*(-0.11499999999999999))+0.10499999999999998)*(flame__a1-flame__a2))+0.36)*(
      flame__a1-flame__a2))+0.55),
      (((((((flame__a1-flame__a2)*0.07500000000000018)+(-0.19999999999999996))*(
      flame__a1-flame__a2))+0.22499999999999998)*(flame__a1-flame__a2))+0.9))))
}
#local flame__c78 = function(flame__a1) {
  flame__c79(flame__a1,
  min(floor(flame__a1),4))
}
#local flame__c77 = function(flame__a1) {
  flame__c78((min(max(flame__a1,0),1)*5))
}
#local flame__g = function(x, y, z) {
  flame__c77(flame__value(x,y,z))
}
// colour channel
#local flame__c82 = function(flame__a1, flame__a2) {
  select((flame__a2-2),select((flame__a2-1),
      (((((flame__a1-flame__a2)*0.005)+(-0.005))*(flame__a1-flame__a2))*(flame__a1-flame__a2)),
      ((((((flame__a1-flame__a2)*0.025)+(-0.02))*(flame__a1-flame__a2))+0.005)*(flame__a1-flame__a2))),
      select((flame__a2-3),
      (((((((flame__a1-flame__a2)*0.12000000000000001)+(-0.09))*(flame__a1-flame__a2))+0.04)*(
      flame__a1-flame__a2))+0.01),select((flame__a2-4),
      (((((((flame__a1-flame__a2)*(-0.11000000000000004))+0.25999999999999995)*(flame__a1-flame__a2))+0.22)*(
      flame__a1-flame__a2))+0.08),
      (((((((flame__a1-flame__a2)*(-0.26500000000000007))+0.3050000000000001)*(
      flame__a1-flame__a2))+0.41000000000000003)*(flame__a1-flame__a2))+0.45))))
}
#local flame__c81 = function(flame__a1) {
  flame__c82(flame__a1,
  min(floor(flame__a1),4))
}
#local flame__c80 = function(flame__a1) {
  flame__c81((min(max(flame__a1,0),1)*5))
}
#local flame__b = function(x, y, z) {
  flame__c80(flame__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (flame__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, flame__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, flame__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, flame__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, flame__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, flame__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, flame__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, flame__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, flame__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, flame__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, flame__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, flame__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (flame__fn) #undef flame__fn #end
  #declare flame__fn = function(x, y, z) { flame__value(x, y, z) }
#break
#case (5)
  #ifdef (flame__fn) #undef flame__fn #end
  #declare flame__fn = function(x, y, z) { flame__r(x, y, z) }
#break
#case (6)
  #ifdef (flame__fn) #undef flame__fn #end
  #declare flame__fn = function(x, y, z) { flame__g(x, y, z) }
#break
#case (7)
  #ifdef (flame__fn) #undef flame__fn #end
  #declare flame__fn = function(x, y, z) { flame__b(x, y, z) }
#break
#case (8)
  #declare flame_value = function(x, y, z) { flame__value(x, y, z) }
  #declare flame_r = function(x, y, z) { flame__r(x, y, z) }
  #declare flame_g = function(x, y, z) { flame__g(x, y, z) }
  #declare flame_b = function(x, y, z) { flame__b(x, y, z) }
#break
#end
#end
#macro flame_pigment(flame__t) flame__at(flame__t, 0) #end
#macro flame_normal(flame__t) flame__at(flame__t, 1) #end
#macro flame_transmit(flame__t) flame__at(flame__t, 2) #end
#macro flame_density(flame__t) flame__at(flame__t, 3) #end
#macro flame_function(flame__t, flame__c)
  #if (flame__c < 0 | flame__c > 3 | flame__c != int(flame__c))
    #error "flame_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  flame__at(flame__t, 4 + flame__c)
  function(x, y, z) { flame__fn(x, y, z) }
#end
// the functions at the time the file is included
flame__at(0, 8)
#end
background { rgb <0, 0, 0> }
camera {
  orthographic
  location <0, 0, 4>
  direction <0, 0, -1>
  right <2, 0, 0>
  up <0, 2, 0>
}
plane {
  z, 0
  texture {
    pigment { flame_pigment(0) }
    finish { ambient 1 diffuse 0 }
  }
}
