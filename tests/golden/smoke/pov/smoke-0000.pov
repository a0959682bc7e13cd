// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: a texture for POV-Ray 3.7 (exact noise)
// time folded: the frame at t = 0 whatever T is
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it over x in [-1, 1], y in [-1, 1] at z = 0, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with smoke__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   smoke_pigment(T): macro, the colour as a pigment:
//       pigment { smoke_pigment(0.5) }
//   smoke_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { smoke_transmit(0.5) }
//   smoke_normal(T): macro, the value as bumps:
//       normal { smoke_normal(0.5) 0.5 }
//   smoke_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { smoke_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   smoke_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = smoke_function(0.5, 0);
//   smoke_value(x, y, z), smoke_r(x, y, z),
//   smoke_g(x, y, z), smoke_b(x, y, z): those functions at the time when the
//       file is included: any (the texture does not change)
//   smoke__inc: declared by the file, which may be included more than once
// (Earlier includes declared smoke_pigment and smoke_normal as objects at the
// ntime when the file was included; write smoke_pigment(ntime) for those now.)
// Media: density { smoke_pigment(T) } fails (a density is not a pigment); use
// smoke_density(T) or the value under a colour map of one's own:
//   #declare F = smoke_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (smoke__inc)
#declare smoke__inc = 1;
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare smoke__c71 = function(smoke__a1, smoke__a2, smoke__a3) {
  ((smoke__a1+(smoke__a2*(smoke__a3-smoke__a1)))*0.96)
}
#declare smoke__c70 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4, smoke__a5, smoke__a6) {
  smoke__c71((smoke__a2+(smoke__a3*(smoke__a4-smoke__a2))),
  (((smoke__a1*smoke__a1)*smoke__a1)*((smoke__a1*((smoke__a1*6)-15))+10)),
  (smoke__a5+(smoke__a3*(smoke__a6-smoke__a5))))
}
#declare smoke__c69 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4, smoke__a5, smoke__a6, smoke__a7, smoke__a8,
    smoke__a9, smoke__a10, smoke__a11) {
  smoke__c70(smoke__a2,
  (smoke__a3+(smoke__a4*(smoke__a5-smoke__a3))),
  (((smoke__a1*smoke__a1)*smoke__a1)*((smoke__a1*((smoke__a1*6)-15))+10)),
  (smoke__a6+(smoke__a4*(smoke__a7-smoke__a6))),
  (smoke__a8+(smoke__a4*(smoke__a9-smoke__a8))),
  (smoke__a10+(smoke__a4*(smoke__a11-smoke__a10))))
}
#declare smoke__c68 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4, smoke__a5, smoke__a6, smoke__a7, smoke__a8,
    smoke__a9, smoke__a10, smoke__a11, smoke__a12, smoke__a13, smoke__a14) {
  smoke__c69(smoke__a3,
  smoke__a4,
  select((smoke__a1-8),select((smoke__a1-4),select((smoke__a1-2),select((smoke__a1-1),(smoke__a2+smoke__a3),
      (smoke__a3-smoke__a2)),select((smoke__a1-3),(smoke__a2-smoke__a3),((-smoke__a2)-smoke__a3))),select((smoke__a1-6),
      select((smoke__a1-5),(smoke__a2+smoke__a4),(smoke__a4-smoke__a2)),select((smoke__a1-7),(smoke__a2-smoke__a4),
      ((-smoke__a2)-smoke__a4)))),select((smoke__a1-12),select((smoke__a1-10),select((smoke__a1-9),
      (smoke__a3+smoke__a4),(smoke__a4-smoke__a3)),select((smoke__a1-11),(smoke__a3-smoke__a4),
      ((-smoke__a3)-smoke__a4))),select((smoke__a1-14),select((smoke__a1-13),(smoke__a2+smoke__a3),
      (smoke__a4-smoke__a3)),select((smoke__a1-15),(smoke__a3-smoke__a2),((-smoke__a3)-smoke__a4))))),
  (((smoke__a2*smoke__a2)*smoke__a2)*((smoke__a2*((smoke__a2*6)-15))+10)),
  select((smoke__a5-8),select((smoke__a5-4),select((smoke__a5-2),select((smoke__a5-1),(smoke__a6+smoke__a3),
      (smoke__a3-smoke__a6)),select((smoke__a5-3),(smoke__a6-smoke__a3),((-smoke__a6)-smoke__a3))),select((smoke__a5-6),
      select((smoke__a5-5),(smoke__a6+smoke__a4),(smoke__a4-smoke__a6)),select((smoke__a5-7),(smoke__a6-smoke__a4),
      ((-smoke__a6)-smoke__a4)))),select((smoke__a5-12),select((smoke__a5-10),select((smoke__a5-9),
      (smoke__a3+smoke__a4),(smoke__a4-smoke__a3)),select((smoke__a5-11),(smoke__a3-smoke__a4),
      ((-smoke__a3)-smoke__a4))),select((smoke__a5-14),select((smoke__a5-13),(smoke__a6+smoke__a3),
      (smoke__a4-smoke__a3)),select((smoke__a5-15),(smoke__a3-smoke__a6),((-smoke__a3)-smoke__a4))))),
  select((smoke__a7-8),select((smoke__a7-4),select((smoke__a7-2),select((smoke__a7-1),(smoke__a2+smoke__a8),
      (smoke__a8-smoke__a2)),select((smoke__a7-3),(smoke__a2-smoke__a8),((-smoke__a2)-smoke__a8))),select((smoke__a7-6),
      select((smoke__a7-5),(smoke__a2+smoke__a4),(smoke__a4-smoke__a2)),select((smoke__a7-7),(smoke__a2-smoke__a4),
      ((-smoke__a2)-smoke__a4)))),select((smoke__a7-12),select((smoke__a7-10),select((smoke__a7-9),
      (smoke__a8+smoke__a4),(smoke__a4-smoke__a8)),select((smoke__a7-11),(smoke__a8-smoke__a4),
      ((-smoke__a8)-smoke__a4))),select((smoke__a7-14),select((smoke__a7-13),(smoke__a2+smoke__a8),
      (smoke__a4-smoke__a8)),select((smoke__a7-15),(smoke__a8-smoke__a2),((-smoke__a8)-smoke__a4))))),
  select((smoke__a9-8),select((smoke__a9-4),select((smoke__a9-2),select((smoke__a9-1),(smoke__a6+smoke__a8),
      (smoke__a8-smoke__a6)),select((smoke__a9-3),(smoke__a6-smoke__a8),((-smoke__a6)-smoke__a8))),select((smoke__a9-6),
      select((smoke__a9-5),(smoke__a6+smoke__a4),(smoke__a4-smoke__a6)),select((smoke__a9-7),(smoke__a6-smoke__a4),
      ((-smoke__a6)-smoke__a4)))),select((smoke__a9-12),select((smoke__a9-10),select((smoke__a9-9),
      (smoke__a8+smoke__a4),(smoke__a4-smoke__a8)),select((smoke__a9-11),(smoke__a8-smoke__a4),
      ((-smoke__a8)-smoke__a4))),select((smoke__a9-14),select((smoke__a9-13),(smoke__a6+smoke__a8),
      (smoke__a4-smoke__a8)),select((smoke__a9-15),(smoke__a8-smoke__a6),((-smoke__a8)-smoke__a4))))),
  select((smoke__a10-8),select((smoke__a10-4),select((smoke__a10-2),select((smoke__a10-1),(smoke__a2+smoke__a3),
      (smoke__a3-smoke__a2)),select((smoke__a10-3),(smoke__a2-smoke__a3),((-smoke__a2)-smoke__a3))),
      select((smoke__a10-6),select((smoke__a10-5),(smoke__a2+smoke__a11),(smoke__a11-smoke__a2)),select((smoke__a10-7),
      (smoke__a2-smoke__a11),((-smoke__a2)-smoke__a11)))),select((smoke__a10-12),select((smoke__a10-10),
      select((smoke__a10-9),(smoke__a3+smoke__a11),(smoke__a11-smoke__a3)),select((smoke__a10-11),
      (smoke__a3-smoke__a11),((-smoke__a3)-smoke__a11))),select((smoke__a10-14),select((smoke__a10-13),
      (smoke__a2+smoke__a3),(smoke__a11-smoke__a3)),select((smoke__a10-15),(smoke__a3-smoke__a2),
      ((-smoke__a3)-smoke__a11))))),
  select((smoke__a12-8),select((smoke__a12-4),select((smoke__a12-2),select((smoke__a12-1),(smoke__a6+smoke__a3),
      (smoke__a3-smoke__a6)),select((smoke__a12-3),(smoke__a6-smoke__a3),((-smoke__a6)-smoke__a3))),
      select((smoke__a12-6),select((smoke__a12-5),(smoke__a6+smoke__a11),(smoke__a11-smoke__a6)),select((smoke__a12-7),
      (smoke__a6-smoke__a11),((-smoke__a6)-smoke__a11)))),select((smoke__a12-12),select((smoke__a12-10),
      select((smoke__a12-9),(smoke__a3+smoke__a11),(smoke__a11-smoke__a3)),select((smoke__a12-11),
      (smoke__a3-smoke__a11),((-smoke__a3)-smoke__a11))),select((smoke__a12-14),select((smoke__a12-13),
      (smoke__a6+smoke__a3),(smoke__a11-smoke__a3)),select((smoke__a12-15),(smoke__a3-smoke__a6),
      ((-smoke__a3)-smoke__a11))))),
  select((smoke__a13-8),select((smoke__a13-4),select((smoke__a13-2),select((smoke__a13-1),(smoke__a2+smoke__a8),
      (smoke__a8-smoke__a2)),select((smoke__a13-3),(smoke__a2-smoke__a8),((-smoke__a2)-smoke__a8))),
      select((smoke__a13-6),select((smoke__a13-5),(smoke__a2+smoke__a11),(smoke__a11-smoke__a2)),select((smoke__a13-7),
      (smoke__a2-smoke__a11),((-smoke__a2)-smoke__a11)))),select((smoke__a13-12),select((smoke__a13-10),
      select((smoke__a13-9),(smoke__a8+smoke__a11),(smoke__a11-smoke__a8)),select((smoke__a13-11),
      (smoke__a8-smoke__a11),((-smoke__a8)-smoke__a11))),select((smoke__a13-14),select((smoke__a13-13),
      (smoke__a2+smoke__a8),(smoke__a11-smoke__a8)),select((smoke__a13-15),(smoke__a8-smoke__a2),
      ((-smoke__a8)-smoke__a11))))),
  select((smoke__a14-8),select((smoke__a14-4),select((smoke__a14-2),select((smoke__a14-1),(smoke__a6+smoke__a8),
      (smoke__a8-smoke__a6)),select((smoke__a14-3),(smoke__a6-smoke__a8),((-smoke__a6)-smoke__a8))),
      select((smoke__a14-6),select((smoke__a14-5),(smoke__a6+smoke__a11),(smoke__a11-smoke__a6)),select((smoke__a14-7),
      (smoke__a6-smoke__a11),((-smoke__a6)-smoke__a11)))),select((smoke__a14-12),select((smoke__a14-10),
      select((smoke__a14-9),(smoke__a8+smoke__a11),(smoke__a11-smoke__a8)),select((smoke__a14-11),
      (smoke__a8-smoke__a11),((-smoke__a8)-smoke__a11))),select((smoke__a14-14),select((smoke__a14-13),
      (smoke__a6+smoke__a8),(smoke__a11-smoke__a8)),select((smoke__a14-15),(smoke__a8-smoke__a6),
      ((-smoke__a8)-smoke__a11))))))
}
#declare smoke__c67 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4, smoke__a5, smoke__a6, smoke__a7) {
  smoke__c68(mod(mod((((smoke__a1*34)+10)*smoke__a1),289),16),
  smoke__a2,
  smoke__a3,
  smoke__a4,
  mod(mod((((smoke__a5*34)+10)*smoke__a5),289),16),
  (smoke__a2-1),
  mod(mod((((smoke__a6*34)+10)*smoke__a6),289),16),
  (smoke__a3-1),
  mod(mod((((smoke__a7*34)+10)*smoke__a7),289),16),
  mod(mod((((smoke__a1*34)+44)*(smoke__a1+1)),289),16),
  (smoke__a4-1),
  mod(mod((((smoke__a5*34)+44)*(smoke__a5+1)),289),16),
  mod(mod((((smoke__a6*34)+44)*(smoke__a6+1)),289),16),
  mod(mod((((smoke__a7*34)+44)*(smoke__a7+1)),289),16))
}
#declare smoke__c66 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4, smoke__a5, smoke__a6) {
  smoke__c67((mod((((smoke__a1*34)+10)*smoke__a1),289)+smoke__a2),
  smoke__a3,
  smoke__a4,
  smoke__a5,
  (mod((((smoke__a6*34)+10)*smoke__a6),289)+smoke__a2),
  (mod((((smoke__a1*34)+44)*(smoke__a1+1)),289)+smoke__a2),
  (mod((((smoke__a6*34)+44)*(smoke__a6+1)),289)+smoke__a2))
}
#declare smoke__c65 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4, smoke__a5, smoke__a6) {
  smoke__c66((mod((((smoke__a1*34)+10)*smoke__a1),289)+smoke__a2),
  smoke__a3,
  smoke__a4,
  smoke__a5,
  smoke__a6,
  (mod((((smoke__a1*34)+44)*(smoke__a1+1)),289)+smoke__a2))
}
#declare smoke__sn0 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4) {
  smoke__c65(mod((floor(smoke__a1)+smoke__a4),289),
  mod((floor(smoke__a2)+smoke__a4),289),
  mod((floor(smoke__a3)+smoke__a4),289),
  (smoke__a1-floor(smoke__a1)),
  (smoke__a2-floor(smoke__a2)),
  (smoke__a3-floor(smoke__a3)))
}
// the texture at time smoke__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro smoke__at(smoke__t, smoke__k)
// texture value
#local smoke__c74 = function(smoke__a1) {
  select((smoke__a1-0.15),0,select((smoke__a1-1.1),((((smoke__a1-0.15)/max(0.9500000000000001,
      0.9500000000000001))*((smoke__a1-0.15)/max(0.9500000000000001,
      0.9500000000000001)))*(3-(((smoke__a1-0.15)/max(0.9500000000000001,0.9500000000000001))*2))),1))
}
#local smoke__c73 = function(smoke__a1, smoke__a2, smoke__a3) {
  smoke__c74((((((abs(smoke__sn0(smoke__a1,smoke__a2,smoke__a3,0))+(abs(smoke__sn0((smoke__a1*2),(smoke__a2*2),
      (smoke__a3*2),1))*0.5))+(abs(smoke__sn0((smoke__a1*4),(smoke__a2*4),(smoke__a3*4),
      2))*0.25))+(abs(smoke__sn0((smoke__a1*8),(smoke__a2*8),(smoke__a3*8),3))*0.125))+(abs(smoke__sn0((smoke__a1*16),
      (smoke__a2*16),(smoke__a3*16),4))*0.0625))*0.9))
}
#local smoke__c72 = function(smoke__a1, smoke__a2, smoke__a3, smoke__a4) {
  smoke__c73((((smoke__a1+smoke__a4)*2.5)+0.1),
  (((smoke__a2+smoke__a4)*2.5)+0.2),
  (((smoke__a3+smoke__a4)*2.5)+0.37))
}
#local smoke__value = function(x, y, z) {
  smoke__c72(x,
  y,
  z,
  (((abs(smoke__sn0((x*2),(y*2),(z*2),0))+(abs(smoke__sn0(((x*2)*2),((y*2)*2),((z*2)*2),
      1))*0.5))+(abs(smoke__sn0(((x*2)*4),((y*2)*4),((z*2)*4),2))*0.25))*0.12))
}
// colour channel
#local smoke__c77 = function(smoke__a1, smoke__a2) {
  select((smoke__a2-1),
      (((((((smoke__a1-smoke__a2)*(-0.05499999999999999))+0.16999999999999998)*(smoke__a1-smoke__a2))+0.115)*(
      smoke__a1-smoke__a2))+0.02),select((smoke__a2-2),
      (((((((smoke__a1-smoke__a2)*(-0.0749999999999999))+0.13499999999999995)*(smoke__a1-smoke__a2))+0.29)*(
      smoke__a1-smoke__a2))+0.25),
      (((((((smoke__a1-smoke__a2)*(-0.14500000000000018))+0.13000000000000006)*(smoke__a1-smoke__a2))+0.335)*(
      smoke__a1-smoke__a2))+0.6)))
}
#local smoke__c76 = function(smoke__a1) {
  smoke__c77(smoke__a1,
  min(floor(smoke__a1),2))
}
#local smoke__c75 = function(smoke__a1) {
  smoke__c76((min(max(smoke__a1,0),1)*3))
}
#local smoke__r = function(x, y, z) {
  smoke__c75(smoke__value(x,y,z))
}
#local smoke__g = function(x, y, z) { smoke__r(x, y, z) }
// colour channel
#local smoke__c80 = function(smoke__a1, smoke__a2) {
  select((smoke__a2-1),
      (((((((smoke__a1-smoke__a2)*(-0.08000000000000002))+0.20500000000000002)*(smoke__a1-smoke__a2))+0.125)*(
      smoke__a1-smoke__a2))+0.03),select((smoke__a2-2),
      (((((((smoke__a1-smoke__a2)*(-0.04999999999999993))+0.09499999999999997)*(smoke__a1-smoke__a2))+0.295)*(
      smoke__a1-smoke__a2))+0.28),
      (((((((smoke__a1-smoke__a2)*(-0.15999999999999992))+0.15499999999999992)*(
      smoke__a1-smoke__a2))+0.33499999999999996)*(smoke__a1-smoke__a2))+0.62)))
}
#local smoke__c79 = function(smoke__a1) {
  smoke__c80(smoke__a1,
  min(floor(smoke__a1),2))
}
#local smoke__c78 = function(smoke__a1) {
  smoke__c79((min(max(smoke__a1,0),1)*3))
}
#local smoke__b = function(x, y, z) {
  smoke__c78(smoke__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (smoke__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, smoke__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, smoke__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, smoke__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, smoke__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, smoke__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, smoke__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, smoke__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, smoke__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, smoke__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, smoke__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, smoke__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (smoke__fn) #undef smoke__fn #end
  #declare smoke__fn = function(x, y, z) { smoke__value(x, y, z) }
#break
#case (5)
  #ifdef (smoke__fn) #undef smoke__fn #end
  #declare smoke__fn = function(x, y, z) { smoke__r(x, y, z) }
#break
#case (6)
  #ifdef (smoke__fn) #undef smoke__fn #end
  #declare smoke__fn = function(x, y, z) { smoke__g(x, y, z) }
#break
#case (7)
  #ifdef (smoke__fn) #undef smoke__fn #end
  #declare smoke__fn = function(x, y, z) { smoke__b(x, y, z) }
#break
#case (8)
  #declare smoke_value = function(x, y, z) { smoke__value(x, y, z) }
  #declare smoke_r = function(x, y, z) { smoke__r(x, y, z) }
  #declare smoke_g = function(x, y, z) { smoke__g(x, y, z) }
  #declare smoke_b = function(x, y, z) { smoke__b(x, y, z) }
#break
#end
#end
#macro smoke_pigment(smoke__t) smoke__at(smoke__t, 0) #end
#macro smoke_normal(smoke__t) smoke__at(smoke__t, 1) #end
#macro smoke_transmit(smoke__t) smoke__at(smoke__t, 2) #end
#macro smoke_density(smoke__t) smoke__at(smoke__t, 3) #end
#macro smoke_function(smoke__t, smoke__c)
  #if (smoke__c < 0 | smoke__c > 3 | smoke__c != int(smoke__c))
    #error "smoke_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  smoke__at(smoke__t, 4 + smoke__c)
  function(x, y, z) { smoke__fn(x, y, z) }
#end
// the functions at the time the file is included
smoke__at(0, 8)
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
    pigment { smoke_pigment(0) }
    finish { ambient 1 diffuse 0 }
  }
}
