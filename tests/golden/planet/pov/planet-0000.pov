// texanim scene for POV-Ray 3.7: an orthographic view of the sphere at 64 x 64 pixels, lit.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: a texture for POV-Ray 3.7 (exact noise)
// time folded: the frame at t = 0 whatever T is
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it on a sphere of radius 1 at the origin, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with planet__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   planet_pigment(T): macro, the colour as a pigment:
//       pigment { planet_pigment(0.5) }
//   planet_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { planet_transmit(0.5) }
//   planet_normal(T): macro, the value as bumps:
//       normal { planet_normal(0.5) 0.5 }
//   planet_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { planet_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   planet_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = planet_function(0.5, 0);
//   planet_value(x, y, z), planet_r(x, y, z),
//   planet_g(x, y, z), planet_b(x, y, z): those functions at the time when the
//       file is included: any (the texture does not change)
//   planet__inc: declared by the file, which may be included more than once
// (Earlier includes declared planet_pigment and planet_normal as objects at the
// ntime when the file was included; write planet_pigment(ntime) for those now.)
// Media: density { planet_pigment(T) } fails (a density is not a pigment); use
// planet_density(T) or the value under a colour map of one's own:
//   #declare F = planet_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (planet__inc)
#declare planet__inc = 1;
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare planet__c71 = function(planet__a1, planet__a2, planet__a3) {
  ((planet__a1+(planet__a2*(planet__a3-planet__a1)))*0.96)
}
#declare planet__c70 = function(planet__a1, planet__a2, planet__a3, planet__a4, planet__a5, planet__a6) {
  planet__c71((planet__a2+(planet__a3*(planet__a4-planet__a2))),
  (((planet__a1*planet__a1)*planet__a1)*((planet__a1*((planet__a1*6)-15))+10)),
  (planet__a5+(planet__a3*(planet__a6-planet__a5))))
}
#declare planet__c69 = function(planet__a1, planet__a2, planet__a3, planet__a4, planet__a5, planet__a6, planet__a7,
    planet__a8, planet__a9, planet__a10, planet__a11) {
  planet__c70(planet__a2,
  (planet__a3+(planet__a4*(planet__a5-planet__a3))),
  (((planet__a1*planet__a1)*planet__a1)*((planet__a1*((planet__a1*6)-15))+10)),
  (planet__a6+(planet__a4*(planet__a7-planet__a6))),
  (planet__a8+(planet__a4*(planet__a9-planet__a8))),
  (planet__a10+(planet__a4*(planet__a11-planet__a10))))
}
#declare planet__c68 = function(planet__a1, planet__a2, planet__a3, planet__a4, planet__a5, planet__a6, planet__a7,
    planet__a8, planet__a9, planet__a10, planet__a11, planet__a12, planet__a13, planet__a14) {
  planet__c69(planet__a3,
  planet__a4,
  select((planet__a1-8),select((planet__a1-4),select((planet__a1-2),select((planet__a1-1),(planet__a2+planet__a3),
      (planet__a3-planet__a2)),select((planet__a1-3),(planet__a2-planet__a3),((-planet__a2)-planet__a3))),
      select((planet__a1-6),select((planet__a1-5),(planet__a2+planet__a4),(planet__a4-planet__a2)),
      select((planet__a1-7),(planet__a2-planet__a4),((-planet__a2)-planet__a4)))),select((planet__a1-12),
      select((planet__a1-10),select((planet__a1-9),(planet__a3+planet__a4),(planet__a4-planet__a3)),
      select((planet__a1-11),(planet__a3-planet__a4),((-planet__a3)-planet__a4))),select((planet__a1-14),
      select((planet__a1-13),(planet__a2+planet__a3),(planet__a4-planet__a3)),select((planet__a1-15),
      (planet__a3-planet__a2),((-planet__a3)-planet__a4))))),
  (((planet__a2*planet__a2)*planet__a2)*((planet__a2*((planet__a2*6)-15))+10)),
  select((planet__a5-8),select((planet__a5-4),select((planet__a5-2),select((planet__a5-1),(planet__a6+planet__a3),
      (planet__a3-planet__a6)),select((planet__a5-3),(planet__a6-planet__a3),((-planet__a6)-planet__a3))),
      select((planet__a5-6),select((planet__a5-5),(planet__a6+planet__a4),(planet__a4-planet__a6)),
      select((planet__a5-7),(planet__a6-planet__a4),((-planet__a6)-planet__a4)))),select((planet__a5-12),
      select((planet__a5-10),select((planet__a5-9),(planet__a3+planet__a4),(planet__a4-planet__a3)),
      select((planet__a5-11),(planet__a3-planet__a4),((-planet__a3)-planet__a4))),select((planet__a5-14),
      select((planet__a5-13),(planet__a6+planet__a3),(planet__a4-planet__a3)),select((planet__a5-15),
      (planet__a3-planet__a6),((-planet__a3)-planet__a4))))),
  select((planet__a7-8),select((planet__a7-4),select((planet__a7-2),select((planet__a7-1),(planet__a2+planet__a8),
      (planet__a8-planet__a2)),select((planet__a7-3),(planet__a2-planet__a8),((-planet__a2)-planet__a8))),
      select((planet__a7-6),select((planet__a7-5),(planet__a2+planet__a4),(planet__a4-planet__a2)),
      select((planet__a7-7),(planet__a2-planet__a4),((-planet__a2)-planet__a4)))),select((planet__a7-12),
      select((planet__a7-10),select((planet__a7-9),(planet__a8+planet__a4),(planet__a4-planet__a8)),
      select((planet__a7-11),(planet__a8-planet__a4),((-planet__a8)-planet__a4))),select((planet__a7-14),
      select((planet__a7-13),(planet__a2+planet__a8),(planet__a4-planet__a8)),select((planet__a7-15),
      (planet__a8-planet__a2),((-planet__a8)-planet__a4))))),
  select((planet__a9-8),select((planet__a9-4),select((planet__a9-2),select((planet__a9-1),(planet__a6+planet__a8),
      (planet__a8-planet__a6)),select((planet__a9-3),(planet__a6-planet__a8),((-planet__a6)-planet__a8))),
      select((planet__a9-6),select((planet__a9-5),(planet__a6+planet__a4),(planet__a4-planet__a6)),
      select((planet__a9-7),(planet__a6-planet__a4),((-planet__a6)-planet__a4)))),select((planet__a9-12),
      select((planet__a9-10),select((planet__a9-9),(planet__a8+planet__a4),(planet__a4-planet__a8)),
      select((planet__a9-11),(planet__a8-planet__a4),((-planet__a8)-planet__a4))),select((planet__a9-14),
      select((planet__a9-13),(planet__a6+planet__a8),(planet__a4-planet__a8)),select((planet__a9-15),
      (planet__a8-planet__a6),((-planet__a8)-planet__a4))))),
  select((planet__a10-8),select((planet__a10-4),select((planet__a10-2),select((planet__a10-1),(planet__a2+planet__a3),
      (planet__a3-planet__a2)),select((planet__a10-3),(planet__a2-planet__a3),((-planet__a2)-planet__a3))),
      select((planet__a10-6),select((planet__a10-5),(planet__a2+planet__a11),(planet__a11-planet__a2)),
      select((planet__a10-7),(planet__a2-planet__a11),((-planet__a2)-planet__a11)))),select((planet__a10-12),
      select((planet__a10-10),select((planet__a10-9),(planet__a3+planet__a11),(planet__a11-planet__a3)),
      select((planet__a10-11),(planet__a3-planet__a11),((-planet__a3)-planet__a11))),select((planet__a10-14),
      select((planet__a10-13),(planet__a2+planet__a3),(planet__a11-planet__a3)),select((planet__a10-15),
      (planet__a3-planet__a2),((-planet__a3)-planet__a11))))),
  select((planet__a12-8),select((planet__a12-4),select((planet__a12-2),select((planet__a12-1),(planet__a6+planet__a3),
      (planet__a3-planet__a6)),select((planet__a12-3),(planet__a6-planet__a3),((-planet__a6)-planet__a3))),
      select((planet__a12-6),select((planet__a12-5),(planet__a6+planet__a11),(planet__a11-planet__a6)),
      select((planet__a12-7),(planet__a6-planet__a11),((-planet__a6)-planet__a11)))),select((planet__a12-12),
      select((planet__a12-10),select((planet__a12-9),(planet__a3+planet__a11),(planet__a11-planet__a3)),
      select((planet__a12-11),(planet__a3-planet__a11),((-planet__a3)-planet__a11))),select((planet__a12-14),
      select((planet__a12-13),(planet__a6+planet__a3),(planet__a11-planet__a3)),select((planet__a12-15),
      (planet__a3-planet__a6),((-planet__a3)-planet__a11))))),
  select((planet__a13-8),select((planet__a13-4),select((planet__a13-2),select((planet__a13-1),(planet__a2+planet__a8),
      (planet__a8-planet__a2)),select((planet__a13-3),(planet__a2-planet__a8),((-planet__a2)-planet__a8))),
      select((planet__a13-6),select((planet__a13-5),(planet__a2+planet__a11),(planet__a11-planet__a2)),
      select((planet__a13-7),(planet__a2-planet__a11),((-planet__a2)-planet__a11)))),select((planet__a13-12),
      select((planet__a13-10),select((planet__a13-9),(planet__a8+planet__a11),(planet__a11-planet__a8)),
      select((planet__a13-11),(planet__a8-planet__a11),((-planet__a8)-planet__a11))),select((planet__a13-14),
      select((planet__a13-13),(planet__a2+planet__a8),(planet__a11-planet__a8)),select((planet__a13-15),
      (planet__a8-planet__a2),((-planet__a8)-planet__a11))))),
  select((planet__a14-8),select((planet__a14-4),select((planet__a14-2),select((planet__a14-1),(planet__a6+planet__a8),
      (planet__a8-planet__a6)),select((planet__a14-3),(planet__a6-planet__a8),((-planet__a6)-planet__a8))),
      select((planet__a14-6),select((planet__a14-5),(planet__a6+planet__a11),(planet__a11-planet__a6)),
      select((planet__a14-7),(planet__a6-planet__a11),((-planet__a6)-planet__a11)))),select((planet__a14-12),
      select((planet__a14-10),select((planet__a14-9),(planet__a8+planet__a11),(planet__a11-planet__a8)),
      select((planet__a14-11),(planet__a8-planet__a11),((-planet__a8)-planet__a11))),select((planet__a14-14),
      select((planet__a14-13),(planet__a6+planet__a8),(planet__a11-planet__a8)),select((planet__a14-15),
      (planet__a8-planet__a6),((-planet__a8)-planet__a11))))))
}
#declare planet__c67 = function(planet__a1, planet__a2, planet__a3, planet__a4, planet__a5, planet__a6, planet__a7) {
  planet__c68(mod(mod((((planet__a1*34)+10)*planet__a1),289),16),
  planet__a2,
  planet__a3,
  planet__a4,
  mod(mod((((planet__a5*34)+10)*planet__a5),289),16),
  (planet__a2-1),
  mod(mod((((planet__a6*34)+10)*planet__a6),289),16),
  (planet__a3-1),
  mod(mod((((planet__a7*34)+10)*planet__a7),289),16),
  mod(mod((((planet__a1*34)+44)*(planet__a1+1)),289),16),
  (planet__a4-1),
  mod(mod((((planet__a5*34)+44)*(planet__a5+1)),289),16),
  mod(mod((((planet__a6*34)+44)*(planet__a6+1)),289),16),
  mod(mod((((planet__a7*34)+44)*(planet__a7+1)),289),16))
}
#declare planet__c66 = function(planet__a1, planet__a2, planet__a3, planet__a4, planet__a5, planet__a6) {
  planet__c67((mod((((planet__a1*34)+10)*planet__a1),289)+planet__a2),
  planet__a3,
  planet__a4,
  planet__a5,
  (mod((((planet__a6*34)+10)*planet__a6),289)+planet__a2),
  (mod((((planet__a1*34)+44)*(planet__a1+1)),289)+planet__a2),
  (mod((((planet__a6*34)+44)*(planet__a6+1)),289)+planet__a2))
}
#declare planet__c65 = function(planet__a1, planet__a2, planet__a3, planet__a4, planet__a5, planet__a6) {
  planet__c66((mod((((planet__a1*34)+10)*planet__a1),289)+planet__a2),
  planet__a3,
  planet__a4,
  planet__a5,
  planet__a6,
  (mod((((planet__a1*34)+44)*(planet__a1+1)),289)+planet__a2))
}
#declare planet__sn0 = function(planet__a1, planet__a2, planet__a3, planet__a4) {
  planet__c65(mod((floor(planet__a1)+planet__a4),289),
  mod((floor(planet__a2)+planet__a4),289),
  mod((floor(planet__a3)+planet__a4),289),
  (planet__a1-floor(planet__a1)),
  (planet__a2-floor(planet__a2)),
  (planet__a3-floor(planet__a3)))
}
// the texture at time planet__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro planet__at(planet__t, planet__k)
// texture value
#local planet__c72 = function(planet__a1, planet__a2, planet__a3) {
  (((((((((planet__sn0(planet__a1,planet__a2,planet__a3,0)+(planet__sn0((planet__a1*2),(planet__a2*2),(planet__a3*2),
      1)*0.5))+(planet__sn0((planet__a1*4),(planet__a2*4),(planet__a3*4),2)*0.25))+(planet__sn0((planet__a1*8),
      (planet__a2*8),(planet__a3*8),3)*0.125))+(planet__sn0((planet__a1*16),(planet__a2*16),(planet__a3*16),
      4)*0.0625))+(planet__sn0((planet__a1*32),(planet__a2*32),(planet__a3*32),
      5)*0.03125))+(planet__sn0((planet__a1*64),(planet__a2*64),(planet__a3*64),
      6)*0.015625))+(planet__sn0((planet__a1*128),(planet__a2*128),(planet__a3*128),7)*0.0078125))*1.25)+0.5)
}
#local planet__value = function(x, y, z) {
  planet__c72(((x*1.5)+0.3),
  ((y*1.5)+0.1),
  ((z*1.5)+0.7))
}
// colour channel
#local planet__c75 = function(planet__a1, planet__a2) {
  select((planet__a2-4),select((planet__a2-2),select((planet__a2-1),0.01,(((planet__a1-planet__a2)*0.01)+0.01)),
      select((planet__a2-3),(((planet__a1-planet__a2)*0.06)+0.02),(((planet__a1-planet__a2)*0.68)+0.08))),
      select((planet__a2-6),select((planet__a2-5),(((planet__a1-planet__a2)*(-0.61))+0.76),
      (((planet__a1-planet__a2)*(-0.09999999999999999))+0.15)),select((planet__a2-7),
      (((planet__a1-planet__a2)*0.35000000000000003)+0.05),(((planet__a1-planet__a2)*0.5499999999999999)+0.4))))
}
#local planet__c74 = function(planet__a1) {
  planet__c75(planet__a1,
  min(floor(planet__a1),7))
}
#local planet__c73 = function(planet__a1) {
  planet__c74((min(max(planet__a1,0),1)*8))
}
#local planet__r = function(x, y, z) {
  planet__c73(planet__value(x,y,z))
}
// colour channel
#local planet__c78 = function(planet__a1, planet__a2) {
  select((planet__a2-4),select((planet__a2-2),select((planet__a2-1),
      (((planet__a1-planet__a2)*0.039999999999999994)+0.02),(((planet__a1-planet__a2)*0.09)+0.06)),
      select((planet__a2-3),(((planet__a1-planet__a2)*0.19999999999999998)+0.15),
      (((planet__a1-planet__a2)*0.35)+0.35))),select((planet__a2-6),select((planet__a2-5),
      (((planet__a1-planet__a2)*(-0.24999999999999994))+0.7),(((planet__a1-planet__a2)*(-0.16999999999999998))+0.45)),
      select((planet__a2-7),(((planet__a1-planet__a2)*0.019999999999999962)+0.28),
      (((planet__a1-planet__a2)*0.6499999999999999)+0.3))))
}
#local planet__c77 = function(planet__a1) {
  planet__c78(planet__a1,
  min(floor(planet__a1),7))
}
#local planet__c76 = function(planet__a1) {
  planet__c77((min(max(planet__a1,0),1)*8))
}
#local planet__g = function(x, y, z) {
  planet__c76(planet__value(x,y,z))
}
// colour channel
#local planet__c81 = function(planet__a1, planet__a2) {
  select((planet__a2-4),select((planet__a2-2),select((planet__a2-1),(((planet__a1-planet__a2)*0.15)+0.15),
      (((planet__a1-planet__a2)*0.15000000000000002)+0.3)),select((planet__a2-3),
      (((planet__a1-planet__a2)*0.14999999999999997)+0.45),(((planet__a1-planet__a2)*(-0.14999999999999997))+0.6))),
      select((planet__a2-6),select((planet__a2-5),(((planet__a1-planet__a2)*(-0.35))+0.45),
      (((planet__a1-planet__a2)*(-0.05))+0.1)),select((planet__a2-7),
      (((planet__a1-planet__a2)*0.15000000000000002)+0.05),(((planet__a1-planet__a2)*0.75)+0.2))))
}
#local planet__c80 = function(planet__a1) {
  planet__c81(planet__a1,
  min(floor(planet__a1),7))
}
#local planet__c79 = function(planet__a1) {
  planet__c80((min(max(planet__a1,0),1)*8))
}
#local planet__b = function(x, y, z) {
  planet__c79(planet__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (planet__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, planet__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, planet__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, planet__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, planet__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, planet__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, planet__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, planet__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, planet__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, planet__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, planet__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, planet__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (planet__fn) #undef planet__fn #end
  #declare planet__fn = function(x, y, z) { planet__value(x, y, z) }
#break
#case (5)
  #ifdef (planet__fn) #undef planet__fn #end
  #declare planet__fn = function(x, y, z) { planet__r(x, y, z) }
#break
#case (6)
  #ifdef (planet__fn) #undef planet__fn #end
  #declare planet__fn = function(x, y, z) { planet__g(x, y, z) }
#break
#case (7)
  #ifdef (planet__fn) #undef planet__fn #end
  #declare planet__fn = function(x, y, z) { planet__b(x, y, z) }
#break
#case (8)
  #declare planet_value = function(x, y, z) { planet__value(x, y, z) }
  #declare planet_r = function(x, y, z) { planet__r(x, y, z) }
  #declare planet_g = function(x, y, z) { planet__g(x, y, z) }
  #declare planet_b = function(x, y, z) { planet__b(x, y, z) }
#break
#end
#end
#macro planet_pigment(planet__t) planet__at(planet__t, 0) #end
#macro planet_normal(planet__t) planet__at(planet__t, 1) #end
#macro planet_transmit(planet__t) planet__at(planet__t, 2) #end
#macro planet_density(planet__t) planet__at(planet__t, 3) #end
#macro planet_function(planet__t, planet__c)
  #if (planet__c < 0 | planet__c > 3 | planet__c != int(planet__c))
    #error "planet_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  planet__at(planet__t, 4 + planet__c)
  function(x, y, z) { planet__fn(x, y, z) }
#end
// the functions at the time the file is included
planet__at(0, 8)
#end
background { rgb <0, 0, 0> }
camera {
  orthographic
  location <0, 0, 4>
  direction <0, 0, -1>
  right <2, 0, 0>
  up <0, 2, 0>
}
light_source {
  <(-1024), 1024, 1024>
  color rgb 1
  parallel
  point_at <0, 0, 0>
  shadowless
}
sphere {
  <0, 0, 0>, 1
  texture {
    pigment { planet_pigment(0) }
    finish { ambient 0.15 diffuse 0.85 brilliance 1 specular 0 phong 0 }
  }
}
