// texanim: a texture for POV-Ray 3.7 (exact noise)
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it over x in [-1, 1], y in [-1, 1] at z = 0, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with lens__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   lens_pigment(T): macro, the colour as a pigment:
//       pigment { lens_pigment(0.5) }
//   lens_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { lens_transmit(0.5) }
//   lens_normal(T): macro, the value as bumps:
//       normal { lens_normal(0.5) 0.5 }
//   lens_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { lens_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   lens_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = lens_function(0.5, 0);
//   lens_value(x, y, z), lens_r(x, y, z),
//   lens_g(x, y, z), lens_b(x, y, z): those functions at the time when the
//       file is included: ntime if declared by then, else 0 (the
//       only names for which that order matters)
//   lens__inc: declared by the file, which may be included more than once
// (Earlier includes declared lens_pigment and lens_normal as objects at the
// ntime when the file was included; write lens_pigment(ntime) for those now.)
// Media: density { lens_pigment(T) } fails (a density is not a pigment); use
// lens_density(T) or the value under a colour map of one's own:
//   #declare F = lens_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (lens__inc)
#declare lens__inc = 1;
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare lens__c71 = function(lens__a1, lens__a2, lens__a3) {
  ((lens__a1+(lens__a2*(lens__a3-lens__a1)))*0.96)
}
#declare lens__c70 = function(lens__a1, lens__a2, lens__a3, lens__a4, lens__a5, lens__a6) {
  lens__c71((lens__a2+(lens__a3*(lens__a4-lens__a2))),
  (((lens__a1*lens__a1)*lens__a1)*((lens__a1*((lens__a1*6)-15))+10)),
  (lens__a5+(lens__a3*(lens__a6-lens__a5))))
}
#declare lens__c69 = function(lens__a1, lens__a2, lens__a3, lens__a4, lens__a5, lens__a6, lens__a7, lens__a8, lens__a9,
    lens__a10, lens__a11) {
  lens__c70(lens__a2,
  (lens__a3+(lens__a4*(lens__a5-lens__a3))),
  (((lens__a1*lens__a1)*lens__a1)*((lens__a1*((lens__a1*6)-15))+10)),
  (lens__a6+(lens__a4*(lens__a7-lens__a6))),
  (lens__a8+(lens__a4*(lens__a9-lens__a8))),
  (lens__a10+(lens__a4*(lens__a11-lens__a10))))
}
#declare lens__c68 = function(lens__a1, lens__a2, lens__a3, lens__a4, lens__a5, lens__a6, lens__a7, lens__a8, lens__a9,
    lens__a10, lens__a11, lens__a12, lens__a13, lens__a14) {
  lens__c69(lens__a3,
  lens__a4,
  select((lens__a1-8),select((lens__a1-4),select((lens__a1-2),select((lens__a1-1),(lens__a2+lens__a3),
      (lens__a3-lens__a2)),select((lens__a1-3),(lens__a2-lens__a3),((-lens__a2)-lens__a3))),select((lens__a1-6),
      select((lens__a1-5),(lens__a2+lens__a4),(lens__a4-lens__a2)),select((lens__a1-7),(lens__a2-lens__a4),
      ((-lens__a2)-lens__a4)))),select((lens__a1-12),select((lens__a1-10),select((lens__a1-9),(lens__a3+lens__a4),
      (lens__a4-lens__a3)),select((lens__a1-11),(lens__a3-lens__a4),((-lens__a3)-lens__a4))),select((lens__a1-14),
      select((lens__a1-13),(lens__a2+lens__a3),(lens__a4-lens__a3)),select((lens__a1-15),(lens__a3-lens__a2),
      ((-lens__a3)-lens__a4))))),
  (((lens__a2*lens__a2)*lens__a2)*((lens__a2*((lens__a2*6)-15))+10)),
  select((lens__a5-8),select((lens__a5-4),select((lens__a5-2),select((lens__a5-1),(lens__a6+lens__a3),
      (lens__a3-lens__a6)),select((lens__a5-3),(lens__a6-lens__a3),((-lens__a6)-lens__a3))),select((lens__a5-6),
      select((lens__a5-5),(lens__a6+lens__a4),(lens__a4-lens__a6)),select((lens__a5-7),(lens__a6-lens__a4),
      ((-lens__a6)-lens__a4)))),select((lens__a5-12),select((lens__a5-10),select((lens__a5-9),(lens__a3+lens__a4),
      (lens__a4-lens__a3)),select((lens__a5-11),(lens__a3-lens__a4),((-lens__a3)-lens__a4))),select((lens__a5-14),
      select((lens__a5-13),(lens__a6+lens__a3),(lens__a4-lens__a3)),select((lens__a5-15),(lens__a3-lens__a6),
      ((-lens__a3)-lens__a4))))),
  select((lens__a7-8),select((lens__a7-4),select((lens__a7-2),select((lens__a7-1),(lens__a2+lens__a8),
      (lens__a8-lens__a2)),select((lens__a7-3),(lens__a2-lens__a8),((-lens__a2)-lens__a8))),select((lens__a7-6),
      select((lens__a7-5),(lens__a2+lens__a4),(lens__a4-lens__a2)),select((lens__a7-7),(lens__a2-lens__a4),
      ((-lens__a2)-lens__a4)))),select((lens__a7-12),select((lens__a7-10),select((lens__a7-9),(lens__a8+lens__a4),
      (lens__a4-lens__a8)),select((lens__a7-11),(lens__a8-lens__a4),((-lens__a8)-lens__a4))),select((lens__a7-14),
      select((lens__a7-13),(lens__a2+lens__a8),(lens__a4-lens__a8)),select((lens__a7-15),(lens__a8-lens__a2),
      ((-lens__a8)-lens__a4))))),
  select((lens__a9-8),select((lens__a9-4),select((lens__a9-2),select((lens__a9-1),(lens__a6+lens__a8),
      (lens__a8-lens__a6)),select((lens__a9-3),(lens__a6-lens__a8),((-lens__a6)-lens__a8))),select((lens__a9-6),
      select((lens__a9-5),(lens__a6+lens__a4),(lens__a4-lens__a6)),select((lens__a9-7),(lens__a6-lens__a4),
      ((-lens__a6)-lens__a4)))),select((lens__a9-12),select((lens__a9-10),select((lens__a9-9),(lens__a8+lens__a4),
      (lens__a4-lens__a8)),select((lens__a9-11),(lens__a8-lens__a4),((-lens__a8)-lens__a4))),select((lens__a9-14),
      select((lens__a9-13),(lens__a6+lens__a8),(lens__a4-lens__a8)),select((lens__a9-15),(lens__a8-lens__a6),
      ((-lens__a8)-lens__a4))))),
  select((lens__a10-8),select((lens__a10-4),select((lens__a10-2),select((lens__a10-1),(lens__a2+lens__a3),
      (lens__a3-lens__a2)),select((lens__a10-3),(lens__a2-lens__a3),((-lens__a2)-lens__a3))),select((lens__a10-6),
      select((lens__a10-5),(lens__a2+lens__a11),(lens__a11-lens__a2)),select((lens__a10-7),(lens__a2-lens__a11),
      ((-lens__a2)-lens__a11)))),select((lens__a10-12),select((lens__a10-10),select((lens__a10-9),(lens__a3+lens__a11),
      (lens__a11-lens__a3)),select((lens__a10-11),(lens__a3-lens__a11),((-lens__a3)-lens__a11))),select((lens__a10-14),
      select((lens__a10-13),(lens__a2+lens__a3),(lens__a11-lens__a3)),select((lens__a10-15),(lens__a3-lens__a2),
      ((-lens__a3)-lens__a11))))),
  select((lens__a12-8),select((lens__a12-4),select((lens__a12-2),select((lens__a12-1),(lens__a6+lens__a3),
      (lens__a3-lens__a6)),select((lens__a12-3),(lens__a6-lens__a3),((-lens__a6)-lens__a3))),select((lens__a12-6),
      select((lens__a12-5),(lens__a6+lens__a11),(lens__a11-lens__a6)),select((lens__a12-7),(lens__a6-lens__a11),
      ((-lens__a6)-lens__a11)))),select((lens__a12-12),select((lens__a12-10),select((lens__a12-9),(lens__a3+lens__a11),
      (lens__a11-lens__a3)),select((lens__a12-11),(lens__a3-lens__a11),((-lens__a3)-lens__a11))),select((lens__a12-14),
      select((lens__a12-13),(lens__a6+lens__a3),(lens__a11-lens__a3)),select((lens__a12-15),(lens__a3-lens__a6),
      ((-lens__a3)-lens__a11))))),
  select((lens__a13-8),select((lens__a13-4),select((lens__a13-2),select((lens__a13-1),(lens__a2+lens__a8),
      (lens__a8-lens__a2)),select((lens__a13-3),(lens__a2-lens__a8),((-lens__a2)-lens__a8))),select((lens__a13-6),
      select((lens__a13-5),(lens__a2+lens__a11),(lens__a11-lens__a2)),select((lens__a13-7),(lens__a2-lens__a11),
      ((-lens__a2)-lens__a11)))),select((lens__a13-12),select((lens__a13-10),select((lens__a13-9),(lens__a8+lens__a11),
      (lens__a11-lens__a8)),select((lens__a13-11),(lens__a8-lens__a11),((-lens__a8)-lens__a11))),select((lens__a13-14),
      select((lens__a13-13),(lens__a2+lens__a8),(lens__a11-lens__a8)),select((lens__a13-15),(lens__a8-lens__a2),
      ((-lens__a8)-lens__a11))))),
  select((lens__a14-8),select((lens__a14-4),select((lens__a14-2),select((lens__a14-1),(lens__a6+lens__a8),
      (lens__a8-lens__a6)),select((lens__a14-3),(lens__a6-lens__a8),((-lens__a6)-lens__a8))),select((lens__a14-6),
      select((lens__a14-5),(lens__a6+lens__a11),(lens__a11-lens__a6)),select((lens__a14-7),(lens__a6-lens__a11),
      ((-lens__a6)-lens__a11)))),select((lens__a14-12),select((lens__a14-10),select((lens__a14-9),(lens__a8+lens__a11),
      (lens__a11-lens__a8)),select((lens__a14-11),(lens__a8-lens__a11),((-lens__a8)-lens__a11))),select((lens__a14-14),
      select((lens__a14-13),(lens__a6+lens__a8),(lens__a11-lens__a8)),select((lens__a14-15),(lens__a8-lens__a6),
      ((-lens__a8)-lens__a11))))))
}
#declare lens__c67 = function(lens__a1, lens__a2, lens__a3, lens__a4, lens__a5, lens__a6, lens__a7) {
  lens__c68(mod(mod((((lens__a1*34)+10)*lens__a1),289),16),
  lens__a2,
  lens__a3,
  lens__a4,
  mod(mod((((lens__a5*34)+10)*lens__a5),289),16),
  (lens__a2-1),
  mod(mod((((lens__a6*34)+10)*lens__a6),289),16),
  (lens__a3-1),
  mod(mod((((lens__a7*34)+10)*lens__a7),289),16),
  mod(mod((((lens__a1*34)+44)*(lens__a1+1)),289),16),
  (lens__a4-1),
  mod(mod((((lens__a5*34)+44)*(lens__a5+1)),289),16),
  mod(mod((((lens__a6*34)+44)*(lens__a6+1)),289),16),
  mod(mod((((lens__a7*34)+44)*(lens__a7+1)),289),16))
}
#declare lens__c66 = function(lens__a1, lens__a2, lens__a3, lens__a4, lens__a5, lens__a6) {
  lens__c67((mod((((lens__a1*34)+10)*lens__a1),289)+lens__a2),
  lens__a3,
  lens__a4,
  lens__a5,
  (mod((((lens__a6*34)+10)*lens__a6),289)+lens__a2),
  (mod((((lens__a1*34)+44)*(lens__a1+1)),289)+lens__a2),
  (mod((((lens__a6*34)+44)*(lens__a6+1)),289)+lens__a2))
}
#declare lens__c65 = function(lens__a1, lens__a2, lens__a3, lens__a4, lens__a5, lens__a6) {
  lens__c66((mod((((lens__a1*34)+10)*lens__a1),289)+lens__a2),
  lens__a3,
  lens__a4,
  lens__a5,
  lens__a6,
  (mod((((lens__a1*34)+44)*(lens__a1+1)),289)+lens__a2))
}
#declare lens__sn0 = function(lens__a1, lens__a2, lens__a3, lens__a4) {
  lens__c65(mod((floor(lens__a1)+lens__a4),289),
  mod((floor(lens__a2)+lens__a4),289),
  mod((floor(lens__a3)+lens__a4),289),
  (lens__a1-floor(lens__a1)),
  (lens__a2-floor(lens__a2)),
  (lens__a3-floor(lens__a3)))
}
// the texture at time lens__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro lens__at(lens__t, lens__k)
// texture value
#local lens__c73 = function(lens__a1, lens__a2, lens__a3) {
  ((sin(min(max((((lens__a1+(lens__a2*0.3))+((((abs(lens__sn0((lens__a1*1.2),(lens__a2*1.2),lens__a3,
      0))+(abs(lens__sn0(((lens__a1*1.2)*2),((lens__a2*1.2)*2),(lens__a3*2),1))*0.5))+(abs(lens__sn0(((lens__a1*1.2)*4),
      ((lens__a2*1.2)*4),(lens__a3*4),2))*0.25))+(abs(lens__sn0(((lens__a1*1.2)*8),((lens__a2*1.2)*8),(lens__a3*8),
      3))*0.125))*0.5))*5),(-1e+15)),1e+15))*0.5)+0.5)
}
#local lens__c72 = function(lens__a1, lens__a2, lens__a3, lens__a4) {
  lens__c73((lens__a1+((lens__a1*lens__a4)*lens__t)),
  (lens__a2+((lens__a2*lens__a4)*lens__t)),
  (((lens__a3+((lens__a3*lens__a4)*lens__t))*1.2)+0.37))
}
#local lens__value = function(x, y, z) {
  lens__c72(x,
  y,
  z,
  select((sqrt((((x*x)+(y*y))+(z*z)))-0.5),2,1))
}
// colour channel
#local lens__c76 = function(lens__a1, lens__a2) {
  select((lens__a2-1),
      (((((((lens__a1-lens__a2)*0.025000000000000022)+0.10000000000000003)*(lens__a1-lens__a2))+0.125)*(
      lens__a1-lens__a2))+0.05),select((lens__a2-2),
      (((((((lens__a1-lens__a2)*(-0.375))+0.525)*(lens__a1-lens__a2))+0.39999999999999997)*(lens__a1-lens__a2))+0.3),
      (((((((lens__a1-lens__a2)*0.17500000000000016)+(-0.4))*(lens__a1-lens__a2))+0.32499999999999996)*(
      lens__a1-lens__a2))+0.85)))
}
#local lens__c75 = function(lens__a1) {
  lens__c76(lens__a1,
  min(floor(lens__a1),2))
}
#local lens__c74 = function(lens__a1) {
  lens__c75((min(max(lens__a1,0),1)*3))
}
#local lens__r = function(x, y, z) {
  lens__c74(lens__value(x,y,z))
}
// colour channel
#local lens__c79 = function(lens__a1, lens__a2) {
  select((lens__a2-1),
      (((((((lens__a1-lens__a2)*(-0.04999999999999993))+0.2)*(lens__a1-lens__a2))+0.15)*(lens__a1-lens__a2))+0.05),
      select((lens__a2-2),
      (((((((lens__a1-lens__a2)*(-0.4))+0.5)*(lens__a1-lens__a2))+0.39999999999999997)*(lens__a1-lens__a2))+0.35),
      (((((((lens__a1-lens__a2)*0.34999999999999987)+(-0.6499999999999999))*(lens__a1-lens__a2))+0.2)*(
      lens__a1-lens__a2))+0.85)))
}
#local lens__c78 = function(lens__a1) {
  lens__c79(lens__a1,
  min(floor(lens__a1),2))
}
#local lens__c77 = function(lens__a1) {
  lens__c78((min(max(lens__a1,0),1)*3))
}
#local lens__g = function(x, y, z) {
  lens__c77(lens__value(x,y,z))
}
// colour channel
#local lens__c82 = function(lens__a1, lens__a2) {
  select((lens__a2-1),
      (((((((lens__a1-lens__a2)*(-0.3799999999999999))+0.62)*(lens__a1-lens__a2))+0.24)*(lens__a1-lens__a2))+0.12),
      select((lens__a2-2),
      (((((((lens__a1-lens__a2)*(-0.1600000000000003))+0.020000000000000184)*(lens__a1-lens__a2))+0.34)*(
      lens__a1-lens__a2))+0.6),
      (((((((lens__a1-lens__a2)*0.5)+(-0.7999999999999998))*(lens__a1-lens__a2))+(-0.09999999999999998))*(
      lens__a1-lens__a2))+0.8)))
}
#local lens__c81 = function(lens__a1) {
  lens__c82(lens__a1,
  min(floor(lens__a1),2))
}
#local lens__c80 = function(lens__a1) {
  lens__c81((min(max(lens__a1,0),1)*3))
}
#local lens__b = function(x, y, z) {
  lens__c80(lens__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (lens__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, lens__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, lens__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, lens__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, lens__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, lens__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, lens__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, lens__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, lens__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, lens__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, lens__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, lens__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (lens__fn) #undef lens__fn #end
  #declare lens__fn = function(x, y, z) { lens__value(x, y, z) }
#break
#case (5)
  #ifdef (lens__fn) #undef lens__fn #end
  #declare lens__fn = function(x, y, z) { lens__r(x, y, z) }
#break
#case (6)
  #ifdef (lens__fn) #undef lens__fn #end
  #declare lens__fn = function(x, y, z) { lens__g(x, y, z) }
#break
#case (7)
  #ifdef (lens__fn) #undef lens__fn #end
  #declare lens__fn = function(x, y, z) { lens__b(x, y, z) }
#break
#case (8)
  #declare lens_value = function(x, y, z) { lens__value(x, y, z) }
  #declare lens_r = function(x, y, z) { lens__r(x, y, z) }
  #declare lens_g = function(x, y, z) { lens__g(x, y, z) }
  #declare lens_b = function(x, y, z) { lens__b(x, y, z) }
#break
#end
#end
#macro lens_pigment(lens__t) lens__at(lens__t, 0) #end
#macro lens_normal(lens__t) lens__at(lens__t, 1) #end
#macro lens_transmit(lens__t) lens__at(lens__t, 2) #end
#macro lens_density(lens__t) lens__at(lens__t, 3) #end
#macro lens_function(lens__t, lens__c)
  #if (lens__c < 0 | lens__c > 3 | lens__c != int(lens__c))
    #error "lens_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  lens__at(lens__t, 4 + lens__c)
  function(x, y, z) { lens__fn(x, y, z) }
#end
// the functions at the time the file is included
#ifdef (ntime) lens__at(ntime, 8) #else lens__at(0, 8) #end
#end
