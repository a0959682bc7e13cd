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
// Public identifiers (all others begin with absorption_t__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   absorption_t_pigment(T): macro, the colour as a pigment:
//       pigment { absorption_t_pigment(0.5) }
//   absorption_t_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { absorption_t_transmit(0.5) }
//   absorption_t_normal(T): macro, the value as bumps:
//       normal { absorption_t_normal(0.5) 0.5 }
//   absorption_t_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { absorption_t_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   absorption_t_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = absorption_t_function(0.5, 0);
//   absorption_t_value(x, y, z), absorption_t_r(x, y, z),
//   absorption_t_g(x, y, z), absorption_t_b(x, y, z): those functions at the time when the
//       file is included: any (the texture does not change)
//   absorption_t__inc: declared by the file, which may be included more than once
// (Earlier includes declared absorption_t_pigment and absorption_t_normal as objects at the
// ntime when the file was included; write absorption_t_pigment(ntime) for those now.)
// Media: density { absorption_t_pigment(T) } fails (a density is not a pigment); use
// absorption_t_density(T) or the value under a colour map of one's own:
//   #declare F = absorption_t_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (absorption_t__inc)
#declare absorption_t__inc = 1;
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare absorption_t__c71 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3) {
  ((absorption_t__a1+(absorption_t__a2*(absorption_t__a3-absorption_t__a1)))*0.96)
}
#declare absorption_t__c70 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3, absorption_t__a4,
    absorption_t__a5, absorption_t__a6) {
  absorption_t__c71((absorption_t__a2+(absorption_t__a3*(absorption_t__a4-absorption_t__a2))),
  (((absorption_t__a1*absorption_t__a1)*absorption_t__a1)*((absorption_t__a1*((absorption_t__a1*6)-15))+10)),
  (absorption_t__a5+(absorption_t__a3*(absorption_t__a6-absorption_t__a5))))
}
#declare absorption_t__c69 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3, absorption_t__a4,
    absorption_t__a5, absorption_t__a6, absorption_t__a7, absorption_t__a8, absorption_t__a9, absorption_t__a10,
    absorption_t__a11) {
  absorption_t__c70(absorption_t__a2,
  (absorption_t__a3+(absorption_t__a4*(absorption_t__a5-absorption_t__a3))),
  (((absorption_t__a1*absorption_t__a1)*absorption_t__a1)*((absorption_t__a1*((absorption_t__a1*6)-15))+10)),
  (absorption_t__a6+(absorption_t__a4*(absorption_t__a7-absorption_t__a6))),
  (absorption_t__a8+(absorption_t__a4*(absorption_t__a9-absorption_t__a8))),
  (absorption_t__a10+(absorption_t__a4*(absorption_t__a11-absorption_t__a10))))
}
#declare absorption_t__c68 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3, absorption_t__a4,
    absorption_t__a5, absorption_t__a6, absorption_t__a7, absorption_t__a8, absorption_t__a9, absorption_t__a10,
    absorption_t__a11, absorption_t__a12, absorption_t__a13, absorption_t__a14) {
  absorption_t__c69(absorption_t__a3,
  absorption_t__a4,
  select((absorption_t__a1-8),select((absorption_t__a1-4),select((absorption_t__a1-2),select((absorption_t__a1-1),
      (absorption_t__a2+absorption_t__a3),(absorption_t__a3-absorption_t__a2)),select((absorption_t__a1-3),
      (absorption_t__a2-absorption_t__a3),((-absorption_t__a2)-absorption_t__a3))),select((absorption_t__a1-6),
      select((absorption_t__a1-5),(absorption_t__a2+absorption_t__a4),(absorption_t__a4-absorption_t__a2)),
      select((absorption_t__a1-7),(absorption_t__a2-absorption_t__a4),((-absorption_t__a2)-absorption_t__a4)))),
      select((absorption_t__a1-12),select((absorption_t__a1-10),select((absorption_t__a1-9),
      (absorption_t__a3+absorption_t__a4),(absorption_t__a4-absorption_t__a3)),select((absorption_t__a1-11),
      (absorption_t__a3-absorption_t__a4),((-absorption_t__a3)-absorption_t__a4))),select((absorption_t__a1-14),
      select((absorption_t__a1-13),(absorption_t__a2+absorption_t__a3),(absorption_t__a4-absorption_t__a3)),
      select((absorption_t__a1-15),(absorption_t__a3-absorption_t__a2),((-absorption_t__a3)-absorption_t__a4))))),
  (((absorption_t__a2*absorption_t__a2)*absorption_t__a2)*((absorption_t__a2*((absorption_t__a2*6)-15))+10)),
  select((absorption_t__a5-8),select((absorption_t__a5-4),select((absorption_t__a5-2),select((absorption_t__a5-1),
      (absorption_t__a6+absorption_t__a3),(absorption_t__a3-absorption_t__a6)),select((absorption_t__a5-3),
      (absorption_t__a6-absorption_t__a3),((-absorption_t__a6)-absorption_t__a3))),select((absorption_t__a5-6),
      select((absorption_t__a5-5),(absorption_t__a6+absorption_t__a4),(absorption_t__a4-absorption_t__a6)),
      select((absorption_t__a5-7),(absorption_t__a6-absorption_t__a4),((-absorption_t__a6)-absorption_t__a4)))),
      select((absorption_t__a5-12),select((absorption_t__a5-10),select((absorption_t__a5-9),
      (absorption_t__a3+absorption_t__a4),(absorption_t__a4-absorption_t__a3)),select((absorption_t__a5-11),
      (absorption_t__a3-absorption_t__a4),((-absorption_t__a3)-absorption_t__a4))),select((absorption_t__a5-14),
      select((absorption_t__a5-13),(absorption_t__a6+absorption_t__a3),(absorption_t__a4-absorption_t__a3)),
      select((absorption_t__a5-15),(absorption_t__a3-absorption_t__a6),((-absorption_t__a3)-absorption_t__a4))))),
  select((absorption_t__a7-8),select((absorption_t__a7-4),select((absorption_t__a7-2),select((absorption_t__a7-1),
      (absorption_t__a2+absorption_t__a8),(absorption_t__a8-absorption_t__a2)),select((absorption_t__a7-3),
      (absorption_t__a2-absorption_t__a8),((-absorption_t__a2)-absorption_t__a8))),select((absorption_t__a7-6),
      select((absorption_t__a7-5),(absorption_t__a2+absorption_t__a4),(absorption_t__a4-absorption_t__a2)),
      select((absorption_t__a7-7),(absorption_t__a2-absorption_t__a4),((-absorption_t__a2)-absorption_t__a4)))),
      select((absorption_t__a7-12),select((absorption_t__a7-10),select((absorption_t__a7-9),
      (absorption_t__a8+absorption_t__a4),(absorption_t__a4-absorption_t__a8)),select((absorption_t__a7-11),
      (absorption_t__a8-absorption_t__a4),((-absorption_t__a8)-absorption_t__a4))),select((absorption_t__a7-14),
      select((absorption_t__a7-13),(absorption_t__a2+absorption_t__a8),(absorption_t__a4-absorption_t__a8)),
      select((absorption_t__a7-15),(absorption_t__a8-absorption_t__a2),((-absorption_t__a8)-absorption_t__a4))))),
  select((absorption_t__a9-8),select((absorption_t__a9-4),select((absorption_t__a9-2),select((absorption_t__a9-1),
      (absorption_t__a6+absorption_t__a8),(absorption_t__a8-absorption_t__a6)),select((absorption_t__a9-3),
      (absorption_t__a6-absorption_t__a8),((-absorption_t__a6)-absorption_t__a8))),select((absorption_t__a9-6),
      select((absorption_t__a9-5),(absorption_t__a6+absorption_t__a4),(absorption_t__a4-absorption_t__a6)),
      select((absorption_t__a9-7),(absorption_t__a6-absorption_t__a4),((-absorption_t__a6)-absorption_t__a4)))),
      select((absorption_t__a9-12),select((absorption_t__a9-10),select((absorption_t__a9-9),
      (absorption_t__a8+absorption_t__a4),(absorption_t__a4-absorption_t__a8)),select((absorption_t__a9-11),
      (absorption_t__a8-absorption_t__a4),((-absorption_t__a8)-absorption_t__a4))),select((absorption_t__a9-14),
      select((absorption_t__a9-13),(absorption_t__a6+absorption_t__a8),(absorption_t__a4-absorption_t__a8)),
      select((absorption_t__a9-15),(absorption_t__a8-absorption_t__a6),((-absorption_t__a8)-absorption_t__a4))))),
  select((absorption_t__a10-8),select((absorption_t__a10-4),select((absorption_t__a10-2),select((absorption_t__a10-1),
      (absorption_t__a2+absorption_t__a3),(absorption_t__a3-absorption_t__a2)),select((absorption_t__a10-3),
      (absorption_t__a2-absorption_t__a3),((-absorption_t__a2)-absorption_t__a3))),select((absorption_t__a10-6),
      select((absorption_t__a10-5),(absorption_t__a2+absorption_t__a11),(absorption_t__a11-absorption_t__a2)),
      select((absorption_t__a10-7),(absorption_t__a2-absorption_t__a11),((-absorption_t__a2)-absorption_t__a11)))),
      select((absorption_t__a10-12),select((absorption_t__a10-10),select((absorption_t__a10-9),
      (absorption_t__a3+absorption_t__a11),(absorption_t__a11-absorption_t__a3)),select((absorption_t__a10-11),
      (absorption_t__a3-absorption_t__a11),((-absorption_t__a3)-absorption_t__a11))),select((absorption_t__a10-14),
      select((absorption_t__a10-13),(absorption_t__a2+absorption_t__a3),(absorption_t__a11-absorption_t__a3)),
      select((absorption_t__a10-15),(absorption_t__a3-absorption_t__a2),((-absorption_t__a3)-absorption_t__a11))))),
  select((absorption_t__a12-8),select((absorption_t__a12-4),select((absorption_t__a12-2),select((absorption_t__a12-1),
      (absorption_t__a6+absorption_t__a3),(absorption_t__a3-absorption_t__a6)),select((absorption_t__a12-3),
      (absorption_t__a6-absorption_t__a3),((-absorption_t__a6)-absorption_t__a3))),select((absorption_t__a12-6),
      select((absorption_t__a12-5),(absorption_t__a6+absorption_t__a11),(absorption_t__a11-absorption_t__a6)),
      select((absorption_t__a12-7),(absorption_t__a6-absorption_t__a11),((-absorption_t__a6)-absorption_t__a11)))),
      select((absorption_t__a12-12),select((absorption_t__a12-10),select((absorption_t__a12-9),
      (absorption_t__a3+absorption_t__a11),(absorption_t__a11-absorption_t__a3)),select((absorption_t__a12-11),
      (absorption_t__a3-absorption_t__a11),((-absorption_t__a3)-absorption_t__a11))),select((absorption_t__a12-14),
      select((absorption_t__a12-13),(absorption_t__a6+absorption_t__a3),(absorption_t__a11-absorption_t__a3)),
      select((absorption_t__a12-15),(absorption_t__a3-absorption_t__a6),((-absorption_t__a3)-absorption_t__a11))))),
  select((absorption_t__a13-8),select((absorption_t__a13-4),select((absorption_t__a13-2),select((absorption_t__a13-1),
      (absorption_t__a2+absorption_t__a8),(absorption_t__a8-absorption_t__a2)),select((absorption_t__a13-3),
      (absorption_t__a2-absorption_t__a8),((-absorption_t__a2)-absorption_t__a8))),select((absorption_t__a13-6),
      select((absorption_t__a13-5),(absorption_t__a2+absorption_t__a11),(absorption_t__a11-absorption_t__a2)),
      select((absorption_t__a13-7),(absorption_t__a2-absorption_t__a11),((-absorption_t__a2)-absorption_t__a11)))),
      select((absorption_t__a13-12),select((absorption_t__a13-10),select((absorption_t__a13-9),
      (absorption_t__a8+absorption_t__a11),(absorption_t__a11-absorption_t__a8)),select((absorption_t__a13-11),
      (absorption_t__a8-absorption_t__a11),((-absorption_t__a8)-absorption_t__a11))),select((absorption_t__a13-14),
      select((absorption_t__a13-13),(absorption_t__a2+absorption_t__a8),(absorption_t__a11-absorption_t__a8)),
      select((absorption_t__a13-15),(absorption_t__a8-absorption_t__a2),((-absorption_t__a8)-absorption_t__a11))))),
  select((absorption_t__a14-8),select((absorption_t__a14-4),select((absorption_t__a14-2),select((absorption_t__a14-1),
      (absorption_t__a6+absorption_t__a8),(absorption_t__a8-absorption_t__a6)),select((absorption_t__a14-3),
      (absorption_t__a6-absorption_t__a8),((-absorption_t__a6)-absorption_t__a8))),select((absorption_t__a14-6),
      select((absorption_t__a14-5),(absorption_t__a6+absorption_t__a11),(absorption_t__a11-absorption_t__a6)),
      select((absorption_t__a14-7),(absorption_t__a6-absorption_t__a11),((-absorption_t__a6)-absorption_t__a11)))),
      select((absorption_t__a14-12),select((absorption_t__a14-10),select((absorption_t__a14-9),
      (absorption_t__a8+absorption_t__a11),(absorption_t__a11-absorption_t__a8)),select((absorption_t__a14-11),
      (absorption_t__a8-absorption_t__a11),((-absorption_t__a8)-absorption_t__a11))),select((absorption_t__a14-14),
      select((absorption_t__a14-13),(absorption_t__a6+absorption_t__a8),(absorption_t__a11-absorption_t__a8)),
      select((absorption_t__a14-15),(absorption_t__a8-absorption_t__a6),((-absorption_t__a8)-absorption_t__a11))))))
}
#declare absorption_t__c67 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3, absorption_t__a4,
    absorption_t__a5, absorption_t__a6, absorption_t__a7) {
  absorption_t__c68(mod(mod((((absorption_t__a1*34)+10)*absorption_t__a1),289),16),
  absorption_t__a2,
  absorption_t__a3,
  absorption_t__a4,
  mod(mod((((absorption_t__a5*34)+10)*absorption_t__a5),289),16),
  (absorption_t__a2-1),
  mod(mod((((absorption_t__a6*34)+10)*absorption_t__a6),289),16),
  (absorption_t__a3-1),
  mod(mod((((absorption_t__a7*34)+10)*absorption_t__a7),289),16),
  mod(mod((((absorption_t__a1*34)+44)*(absorption_t__a1+1)),289),16),
  (absorption_t__a4-1),
  mod(mod((((absorption_t__a5*34)+44)*(absorption_t__a5+1)),289),16),
  mod(mod((((absorption_t__a6*34)+44)*(absorption_t__a6+1)),289),16),
  mod(mod((((absorption_t__a7*34)+44)*(absorption_t__a7+1)),289),16))
}
#declare absorption_t__c66 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3, absorption_t__a4,
    absorption_t__a5, absorption_t__a6) {
  absorption_t__c67((mod((((absorption_t__a1*34)+10)*absorption_t__a1),289)+absorption_t__a2),
  absorption_t__a3,
  absorption_t__a4,
  absorption_t__a5,
  (mod((((absorption_t__a6*34)+10)*absorption_t__a6),289)+absorption_t__a2),
  (mod((((absorption_t__a1*34)+44)*(absorption_t__a1+1)),289)+absorption_t__a2),
  (mod((((absorption_t__a6*34)+44)*(absorption_t__a6+1)),289)+absorption_t__a2))
}
#declare absorption_t__c65 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3, absorption_t__a4,
    absorption_t__a5, absorption_t__a6) {
  absorption_t__c66((mod((((absorption_t__a1*34)+10)*absorption_t__a1),289)+absorption_t__a2),
  absorption_t__a3,
  absorption_t__a4,
  absorption_t__a5,
  absorption_t__a6,
  (mod((((absorption_t__a1*34)+44)*(absorption_t__a1+1)),289)+absorption_t__a2))
}
#declare absorption_t__sn0 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3, absorption_t__a4) {
  absorption_t__c65(mod((floor(absorption_t__a1)+absorption_t__a4),289),
  mod((floor(absorption_t__a2)+absorption_t__a4),289),
  mod((floor(absorption_t__a3)+absorption_t__a4),289),
  (absorption_t__a1-floor(absorption_t__a1)),
  (absorption_t__a2-floor(absorption_t__a2)),
  (absorption_t__a3-floor(absorption_t__a3)))
}
// the texture at time absorption_t__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro absorption_t__at(absorption_t__t, absorption_t__k)
// texture value
#local absorption_t__c72 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3) {
  (((((((absorption_t__sn0(absorption_t__a1,absorption_t__a2,absorption_t__a3,
      0)+(absorption_t__sn0((absorption_t__a1*2),(absorption_t__a2*2),(absorption_t__a3*2),
      1)*0.5))+(absorption_t__sn0((absorption_t__a1*4),(absorption_t__a2*4),(absorption_t__a3*4),
      2)*0.25))+(absorption_t__sn0((absorption_t__a1*8),(absorption_t__a2*8),(absorption_t__a3*8),
      3)*0.125))+(absorption_t__sn0((absorption_t__a1*16),(absorption_t__a2*16),(absorption_t__a3*16),
      4)*0.0625))+(absorption_t__sn0((absorption_t__a1*32),(absorption_t__a2*32),(absorption_t__a3*32),
      5)*0.03125))*0.7)+0.5)
}
#local absorption_t__value = function(x, y, z) {
  absorption_t__c72(((x*3)+0.2),
  ((y*3)+0.4),
  ((z*3)+0.37))
}
// colour channel
#local absorption_t__c75 = function(absorption_t__a1, absorption_t__a2) {
  select((absorption_t__a2-4),select((absorption_t__a2-2),select((absorption_t__a2-1),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.15000000000000002))+0.2)*(
      absorption_t__a1-absorption_t__a2))+0.05)*(absorption_t__a1-absorption_t__a2))+0.1),
      ((((((absorption_t__a1-absorption_t__a2)*0.10000000000000003)+(-0.2))*(absorption_t__a1-absorption_t__a2))*(
      absorption_t__a1-absorption_t__a2))+0.2)),select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*0.10000000000000002)+(-0.09999999999999999))*(
      absorption_t__a1-absorption_t__a2))+(-0.1))*(absorption_t__a1-absorption_t__a2))+0.1),
      (((((absorption_t__a1-absorption_t__a2)*0.09999999999999998)+5.551115123125783e-17)*(
      absorption_t__a1-absorption_t__a2))*(absorption_t__a1-absorption_t__a2)))),select((absorption_t__a2-6),
      select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.2999999999999999))+0.49999999999999994)*(
      absorption_t__a1-absorption_t__a2))+0.3)*(absorption_t__a1-absorption_t__a2))+0.1),
      (((((((absorption_t__a1-absorption_t__a2)*(-2.220446049250313e-16))+(-0.09999999999999987))*(
      absorption_t__a1-absorption_t__a2))+0.4)*(absorption_t__a1-absorption_t__a2))+0.6)),select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*5.551115123125783e-17)+(-0.09999999999999992))*(
      absorption_t__a1-absorption_t__a2))+0.2)*(absorption_t__a1-absorption_t__a2))+0.9),select((absorption_t__a2-8),
      ((((((absorption_t__a1-absorption_t__a2)*0.04999999999999993)+(-0.15000000000000002))*(
      absorption_t__a1-absorption_t__a2))*(absorption_t__a1-absorption_t__a2))+1),
      (((((((absorption_t__a1-absorption_t__a2)*0.15000000000000024)+(-0.20000000000000007))*(
      absorption_t__a1-absorption_t__a2))+(-0.15000000000000002))*(absorption_t__a1-absorption_t__a2))+0.9)))))
}
#local absorption_t__c74 = function(absorption_t__a1) {
  absorption_t__c75(absorption_t__a1,
  min(floor(absorption_t__a1),8))
}
#local absorption_t__c73 = function(absorption_t__a1) {
  absorption_t__c74((min(max(absorption_t__a1,0),1)*9))
}
#local absorption_t__r = function(x, y, z) {
  absorption_t__c73(absorption_t__value(x,y,z))
}
// colour channel
#local absorption_t__c78 = function(absorption_t__a1, absorption_t__a2) {
  select((absorption_t__a2-4),select((absorption_t__a2-2),select((absorption_t__a2-1),
      ((((((absorption_t__a1-absorption_t__a2)*(-2.7755575615628914e-17))+0.05000000000000002)*(
      absorption_t__a1-absorption_t__a2))+0.05)*(absorption_t__a1-absorption_t__a2)),
      (((((((absorption_t__a1-absorption_t__a2)*5.551115123125783e-17)+0.04999999999999999)*(
      absorption_t__a1-absorption_t__a2))+0.15)*(absorption_t__a1-absorption_t__a2))+0.1)),select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.14999999999999997))+0.19999999999999996)*(
      absorption_t__a1-absorption_t__a2))+0.25)*(absorption_t__a1-absorption_t__a2))+0.3),
      (((((((absorption_t__a1-absorption_t__a2)*0.10000000000000009)+(-0.20000000000000007))*(
      absorption_t__a1-absorption_t__a2))+0.19999999999999998)*(absorption_t__a1-absorption_t__a2))+0.6))),
      select((absorption_t__a2-6),select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.05000000000000038))+0.050000000000000155)*(
      absorption_t__a1-absorption_t__a2))+0.10000000000000003)*(absorption_t__a1-absorption_t__a2))+0.7),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.09999999999999998))+0.050000000000000044)*(
      absorption_t__a1-absorption_t__a2))+0.050000000000000044)*(absorption_t__a1-absorption_t__a2))+0.8)),
      select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*0.15000000000000016)+(-0.29999999999999993))*(
      absorption_t__a1-absorption_t__a2))+(-0.15000000000000002))*(absorption_t__a1-absorption_t__a2))+0.8),
      select((absorption_t__a2-8),
      (((((((absorption_t__a1-absorption_t__a2)*0.04999999999999993)+(-0.04999999999999993))*(
      absorption_t__a1-absorption_t__a2))+(-0.30000000000000004))*(absorption_t__a1-absorption_t__a2))+0.5),
      ((((((absorption_t__a1-absorption_t__a2)*0.050000000000000044)*(absorption_t__a1-absorption_t__a2))+(-0.25))*(
      absorption_t__a1-absorption_t__a2))+0.2)))))
}
#local absorption_t__c77 = function(absorption_t__a1) {
  absorption_t__c78(absorption_t__a1,
  min(floor(absorption_t__a1),8))
}
#local absorption_t__c76 = function(absorption_t__a1) {
  absorption_t__c77((min(max(absorption_t__a1,0),1)*9))
}
#local absorption_t__g = function(x, y, z) {
  absorption_t__c76(absorption_t__value(x,y,z))
}
// colour channel
#local absorption_t__c81 = function(absorption_t__a1, absorption_t__a2) {
  select((absorption_t__a2-4),select((absorption_t__a2-2),select((absorption_t__a2-1),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.19999999999999996))+0.35)*(
      absorption_t__a1-absorption_t__a2))+0.15)*(absorption_t__a1-absorption_t__a2))+0.3),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.10000000000000031))+0.050000000000000155)*(
      absorption_t__a1-absorption_t__a2))+0.25)*(absorption_t__a1-absorption_t__a2))+0.6)),select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*3.0531133177191805e-16)+(-0.15))*(
      absorption_t__a1-absorption_t__a2))+0.04999999999999999)*(absorption_t__a1-absorption_t__a2))+0.8),
      (((((((absorption_t__a1-absorption_t__a2)*0.24999999999999983)+(-0.39999999999999997))*(
      absorption_t__a1-absorption_t__a2))+(-0.25))*(absorption_t__a1-absorption_t__a2))+0.7))),
      select((absorption_t__a2-6),select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*(-4.163336342344337e-17))+0.09999999999999996)*(
      absorption_t__a1-absorption_t__a2))+(-0.3))*(absorption_t__a1-absorption_t__a2))+0.3),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.15))+0.25)*(absorption_t__a1-absorption_t__a2))+(
      -0.09999999999999999))*(absorption_t__a1-absorption_t__a2))+0.1)),select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*0.15000000000000002)+(-0.2))*(absorption_t__a1-absorption_t__a2))+(
      -0.05))*(absorption_t__a1-absorption_t__a2))+0.1),select((absorption_t__a2-8),
      (((((absorption_t__a1-absorption_t__a2)*(-0.1))+0.20000000000000004)*(absorption_t__a1-absorption_t__a2))*(
      absorption_t__a1-absorption_t__a2)),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.05000000000000002))+0.05000000000000002)*(
      absorption_t__a1-absorption_t__a2))+0.1)*(absorption_t__a1-absorption_t__a2))+0.1)))))
}
#local absorption_t__c80 = function(absorption_t__a1) {
  absorption_t__c81(absorption_t__a1,
  min(floor(absorption_t__a1),8))
}
#local absorption_t__c79 = function(absorption_t__a1) {
  absorption_t__c80((min(max(absorption_t__a1,0),1)*9))
}
#local absorption_t__b = function(x, y, z) {
  absorption_t__c79(absorption_t__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (absorption_t__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, absorption_t__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, absorption_t__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, absorption_t__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, absorption_t__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, absorption_t__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, absorption_t__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, absorption_t__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, absorption_t__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, absorption_t__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, absorption_t__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, absorption_t__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (absorption_t__fn) #undef absorption_t__fn #end
  #declare absorption_t__fn = function(x, y, z) { absorption_t__value(x, y, z) }
#break
#case (5)
  #ifdef (absorption_t__fn) #undef absorption_t__fn #end
  #declare absorption_t__fn = function(x, y, z) { absorption_t__r(x, y, z) }
#break
#case (6)
  #ifdef (absorption_t__fn) #undef absorption_t__fn #end
  #declare absorption_t__fn = function(x, y, z) { absorption_t__g(x, y, z) }
#break
#case (7)
  #ifdef (absorption_t__fn) #undef absorption_t__fn #end
  #declare absorption_t__fn = function(x, y, z) { absorption_t__b(x, y, z) }
#break
#case (8)
  #declare absorption_t_value = function(x, y, z) { absorption_t__value(x, y, z) }
  #declare absorption_t_r = function(x, y, z) { absorption_t__r(x, y, z) }
  #declare absorption_t_g = function(x, y, z) { absorption_t__g(x, y, z) }
  #declare absorption_t_b = function(x, y, z) { absorption_t__b(x, y, z) }
#break
#end
#end
#macro absorption_t_pigment(absorption_t__t) absorption_t__at(absorption_t__t, 0) #end
#macro absorption_t_normal(absorption_t__t) absorption_t__at(absorption_t__t, 1) #end
#macro absorption_t_transmit(absorption_t__t) absorption_t__at(absorption_t__t, 2) #end
#macro absorption_t_density(absorption_t__t) absorption_t__at(absorption_t__t, 3) #end
#macro absorption_t_function(absorption_t__t, absorption_t__c)
  #if (absorption_t__c < 0 | absorption_t__c > 3 | absorption_t__c != int(absorption_t__c))
    #error "absorption_t_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  absorption_t__at(absorption_t__t, 4 + absorption_t__c)
  function(x, y, z) { absorption_t__fn(x, y, z) }
#end
// the functions at the time the file is included
absorption_t__at(0, 8)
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
    pigment { absorption_t_pigment(0) }
    finish { ambient 1 diffuse 0 }
  }
}
