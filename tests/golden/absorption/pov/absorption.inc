// texanim: a texture for POV-Ray 3.7 (exact noise)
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
//       file is included: ntime if declared by then, else 0 (the
//       only names for which that order matters)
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
#local absorption_t__u72 = max(absorption_t__t,0);
#local absorption_t__u73 = min(absorption_t__u72,1);
#local absorption_t__u74 = pow(absorption_t__u73,4);
#local absorption_t__u75 = (1-absorption_t__u74);
#local absorption_t__u76 = (0.1*absorption_t__u75);
#local absorption_t__u77 = (0.02*absorption_t__u74);
#local absorption_t__u78 = (absorption_t__u76+absorption_t__u77);
#local absorption_t__u79 = ((-0.5)*absorption_t__u78);
#local absorption_t__u80 = (1.5*absorption_t__u78);
#local absorption_t__u81 = (absorption_t__u79+absorption_t__u80);
#local absorption_t__u82 = pow(absorption_t__u73,3.5);
#local absorption_t__u83 = (1-absorption_t__u82);
#local absorption_t__u84 = (0.2*absorption_t__u83);
#local absorption_t__u85 = (0.03*absorption_t__u82);
#local absorption_t__u86 = (absorption_t__u84+absorption_t__u85);
#local absorption_t__u87 = ((-1.5)*absorption_t__u86);
#local absorption_t__u88 = (absorption_t__u81+absorption_t__u87);
#local absorption_t__u89 = pow(absorption_t__u73,3);
#local absorption_t__u90 = (1-absorption_t__u89);
#local absorption_t__u91 = (0.1*absorption_t__u90);
#local absorption_t__u92 = (0.04*absorption_t__u89);
#local absorption_t__u93 = (absorption_t__u91+absorption_t__u92);
#local absorption_t__u94 = (0.5*absorption_t__u93);
#local absorption_t__u95 = (absorption_t__u88+absorption_t__u94);
#local absorption_t__u96 = ((-2.5)*absorption_t__u78);
#local absorption_t__u97 = (absorption_t__u78+absorption_t__u96);
#local absorption_t__u98 = (2*absorption_t__u86);
#local absorption_t__u99 = (absorption_t__u97+absorption_t__u98);
#local absorption_t__u100 = ((-0.5)*absorption_t__u93);
#local absorption_t__u101 = (absorption_t__u99+absorption_t__u100);
#local absorption_t__u102 = (0.5*absorption_t__u86);
#local absorption_t__u103 = (absorption_t__u79+absorption_t__u102);
#local absorption_t__u104 = (1.5*absorption_t__u86);
#local absorption_t__u105 = (absorption_t__u79+absorption_t__u104);
#local absorption_t__u106 = ((-1.5)*absorption_t__u93);
#local absorption_t__u107 = (absorption_t__u105+absorption_t__u106);
#local absorption_t__u108 = pow(absorption_t__u73,2.5);
#local absorption_t__u109 = (0.05*absorption_t__u108);
#local absorption_t__u110 = (0.5*absorption_t__u109);
#local absorption_t__u111 = (absorption_t__u107+absorption_t__u110);
#local absorption_t__u112 = ((-2.5)*absorption_t__u86);
#local absorption_t__u113 = (absorption_t__u78+absorption_t__u112);
#local absorption_t__u114 = (2*absorption_t__u93);
#local absorption_t__u115 = (absorption_t__u113+absorption_t__u114);
#local absorption_t__u116 = ((-0.5)*absorption_t__u109);
#local absorption_t__u117 = (absorption_t__u115+absorption_t__u116);
#local absorption_t__u118 = (absorption_t__u79+absorption_t__u94);
#local absorption_t__u119 = ((-0.5)*absorption_t__u86);
#local absorption_t__u120 = (1.5*absorption_t__u93);
#local absorption_t__u121 = (absorption_t__u119+absorption_t__u120);
#local absorption_t__u122 = ((-1.5)*absorption_t__u109);
#local absorption_t__u123 = (absorption_t__u121+absorption_t__u122);
#local absorption_t__u124 = pow(absorption_t__u73,2);
#local absorption_t__u125 = (1-absorption_t__u124);
#local absorption_t__u126 = (0.1*absorption_t__u125);
#local absorption_t__u127 = (0.06*absorption_t__u124);
#local absorption_t__u128 = (absorption_t__u126+absorption_t__u127);
#local absorption_t__u129 = (0.5*absorption_t__u128);
#local absorption_t__u130 = (absorption_t__u123+absorption_t__u129);
#local absorption_t__u131 = ((-2.5)*absorption_t__u93);
#local absorption_t__u132 = (absorption_t__u86+absorption_t__u131);
#local absorption_t__u133 = (2*absorption_t__u109);
#local absorption_t__u134 = (absorption_t__u132+absorption_t__u133);
#local absorption_t__u135 = ((-0.5)*absorption_t__u128);
#local absorption_t__u136 = (absorption_t__u134+absorption_t__u135);
#local absorption_t__u137 = (absorption_t__u119+absorption_t__u110);
#local absorption_t__u138 = (1.5*absorption_t__u109);
#local absorption_t__u139 = (absorption_t__u100+absorption_t__u138);
#local absorption_t__u140 = ((-1.5)*absorption_t__u128);
#local absorption_t__u141 = (absorption_t__u139+absorption_t__u140);
#local absorption_t__u142 = pow(absorption_t__u73,1.6);
#local absorption_t__u143 = (1-absorption_t__u142);
#local absorption_t__u144 = (0.6*absorption_t__u143);
#local absorption_t__u145 = (0.07*absorption_t__u142);
#local absorption_t__u146 = (absorption_t__u144+absorption_t__u145);
#local absorption_t__u147 = (0.5*absorption_t__u146);
#local absorption_t__u148 = (absorption_t__u141+absorption_t__u147);
#local absorption_t__u149 = ((-2.5)*absorption_t__u109);
#local absorption_t__u150 = (absorption_t__u93+absorption_t__u149);
#local absorption_t__u151 = (2*absorption_t__u128);
#local absorption_t__u152 = (absorption_t__u150+absorption_t__u151);
#local absorption_t__u153 = ((-0.5)*absorption_t__u146);
#local absorption_t__u154 = (absorption_t__u152+absorption_t__u153);
#local absorption_t__u155 = (absorption_t__u100+absorption_t__u129);
#local absorption_t__u156 = (1.5*absorption_t__u128);
#local absorption_t__u157 = (absorption_t__u116+absorption_t__u156);
#local absorption_t__u158 = ((-1.5)*absorption_t__u146);
#local absorption_t__u159 = (absorption_t__u157+absorption_t__u158);
#local absorption_t__u160 = pow(absorption_t__u73,1.3);
#local absorption_t__u161 = (1-absorption_t__u160);
#local absorption_t__u162 = (0.9*absorption_t__u161);
#local absorption_t__u163 = (0.08*absorption_t__u160);
#local absorption_t__u164 = (absorption_t__u162+absorption_t__u163);
#local absorption_t__u165 = (0.5*absorption_t__u164);
#local absorption_t__u166 = (absorption_t__u159+absorption_t__u165);
#local absorption_t__u167 = ((-2.5)*absorption_t__u128);
#local absorption_t__u168 = (absorption_t__u109+absorption_t__u167);
#local absorption_t__u169 = (2*absorption_t__u146);
#local absorption_t__u170 = (absorption_t__u168+absorption_t__u169);
#local absorption_t__u171 = ((-0.5)*absorption_t__u164);
#local absorption_t__u172 = (absorption_t__u170+absorption_t__u171);
#local absorption_t__u173 = (absorption_t__u116+absorption_t__u147);
#local absorption_t__u174 = (1.5*absorption_t__u146);
#local absorption_t__u175 = (absorption_t__u135+absorption_t__u174);
#local absorption_t__u176 = ((-1.5)*absorption_t__u164);
#local absorption_t__u177 = (absorption_t__u175+absorption_t__u176);
#local absorption_t__u178 = (1-absorption_t__u73);
#local absorption_t__u179 = (0.09*absorption_t__u73);
#local absorption_t__u180 = (absorption_t__u178+absorption_t__u179);
#local absorption_t__u181 = (0.5*absorption_t__u180);
#local absorption_t__u182 = (absorption_t__u177+absorption_t__u181);
#local absorption_t__u183 = ((-2.5)*absorption_t__u146);
#local absorption_t__u184 = (absorption_t__u128+absorption_t__u183);
#local absorption_t__u185 = (2*absorption_t__u164);
#local absorption_t__u186 = (absorption_t__u184+absorption_t__u185);
#local absorption_t__u187 = ((-0.5)*absorption_t__u180);
#local absorption_t__u188 = (absorption_t__u186+absorption_t__u187);
#local absorption_t__u189 = (absorption_t__u135+absorption_t__u165);
#local absorption_t__u190 = (1.5*absorption_t__u164);
#local absorption_t__u191 = (absorption_t__u153+absorption_t__u190);
#local absorption_t__u192 = ((-1.5)*absorption_t__u180);
#local absorption_t__u193 = (absorption_t__u191+absorption_t__u192);
#local absorption_t__u194 = pow(absorption_t__u73,0.7);
#local absorption_t__u195 = (1-absorption_t__u194);
#local absorption_t__u196 = (0.9*absorption_t__u195);
#local absorption_t__u197 = (0.1*absorption_t__u194);
#local absorption_t__u198 = (absorption_t__u196+absorption_t__u197);
#local absorption_t__u199 = (0.5*absorption_t__u198);
#local absorption_t__u200 = (absorption_t__u193+absorption_t__u199);
#local absorption_t__u201 = ((-2.5)*absorption_t__u164);
#local absorption_t__u202 = (absorption_t__u146+absorption_t__u201);
#local absorption_t__u203 = (2*absorption_t__u180);
#local absorption_t__u204 = (absorption_t__u202+absorption_t__u203);
#local absorption_t__u205 = ((-0.5)*absorption_t__u198);
#local absorption_t__u206 = (absorption_t__u204+absorption_t__u205);
#local absorption_t__u207 = (absorption_t__u153+absorption_t__u181);
#local absorption_t__u208 = (1.5*absorption_t__u180);
#local absorption_t__u209 = (absorption_t__u171+absorption_t__u208);
#local absorption_t__u210 = ((-1.5)*absorption_t__u198);
#local absorption_t__u211 = (absorption_t__u209+absorption_t__u210);
#local absorption_t__u212 = pow(absorption_t__u73,0.5);
#local absorption_t__u213 = (1-absorption_t__u212);
#local absorption_t__u214 = (0.7*absorption_t__u213);
#local absorption_t__u215 = (0.11*absorption_t__u212);
#local absorption_t__u216 = (absorption_t__u214+absorption_t__u215);
#local absorption_t__u217 = (0.5*absorption_t__u216);
#local absorption_t__u218 = (absorption_t__u211+absorption_t__u217);
#local absorption_t__u219 = ((-2.5)*absorption_t__u180);
#local absorption_t__u220 = (absorption_t__u164+absorption_t__u219);
#local absorption_t__u221 = (2*absorption_t__u198);
#local absorption_t__u222 = (absorption_t__u220+absorption_t__u221);
#local absorption_t__u223 = ((-0.5)*absorption_t__u216);
#local absorption_t__u224 = (absorption_t__u222+absorption_t__u223);
#local absorption_t__u225 = (absorption_t__u171+absorption_t__u199);
#local absorption_t__u226 = (1.5*absorption_t__u198);
#local absorption_t__u227 = (absorption_t__u187+absorption_t__u226);
#local absorption_t__u228 = ((-1.5)*absorption_t__u216);
#local absorption_t__u229 = (absorption_t__u227+absorption_t__u228);
#local absorption_t__u230 = (absorption_t__u229+absorption_t__u217);
#local absorption_t__u231 = ((-2.5)*absorption_t__u198);
#local absorption_t__u232 = (absorption_t__u180+absorption_t__u231);
#local absorption_t__u233 = (2*absorption_t__u216);
#local absorption_t__u234 = (absorption_t__u232+absorption_t__u233);
#local absorption_t__u235 = (absorption_t__u234+absorption_t__u223);
#local absorption_t__u236 = (absorption_t__u187+absorption_t__u217);
#local absorption_t__u237 = ((-0.5)*absorption_t__u77);
#local absorption_t__u238 = (1.5*absorption_t__u77);
#local absorption_t__u239 = (absorption_t__u237+absorption_t__u238);
#local absorption_t__u240 = (0.1*absorption_t__u83);
#local absorption_t__u241 = (absorption_t__u240+absorption_t__u85);
#local absorption_t__u242 = ((-1.5)*absorption_t__u241);
#local absorption_t__u243 = (absorption_t__u239+absorption_t__u242);
#local absorption_t__u244 = (0.3*absorption_t__u90);
#local absorption_t__u245 = (absorption_t__u244+absorption_t__u92);
#local absorption_t__u246 = (0.5*absorption_t__u245);
#local absorption_t__u247 = (absorption_t__u243+absorption_t__u246);
#local absorption_t__u248 = ((-2.5)*absorption_t__u77);
#local absorption_t__u249 = (absorption_t__u77+absorption_t__u248);
#local absorption_t__u250 = (2*absorption_t__u241);
#local absorption_t__u251 = (absorption_t__u249+absorption_t__u250);
#local absorption_t__u252 = ((-0.5)*absorption_t__u245);
#local absorption_t__u253 = (absorption_t__u251+absorption_t__u252);
#local absorption_t__u254 = (0.5*absorption_t__u241);
#local absorption_t__u255 = (absorption_t__u237+absorption_t__u254);
#local absorption_t__u256 = (1.5*absorption_t__u241);
#local absorption_t__u257 = (absorption_t__u237+absorption_t__u256);
#local absorption_t__u258 = ((-1.5)*absorption_t__u245);
#local absorption_t__u259 = (absorption_t__u257+absorption_t__u258);
#local absorption_t__u260 = (1-absorption_t__u108);
#local absorption_t__u261 = (0.6*absorption_t__u260);
#local absorption_t__u262 = (absorption_t__u261+absorption_t__u109);
#local absorption_t__u263 = (0.5*absorption_t__u262);
#local absorption_t__u264 = (absorption_t__u259+absorption_t__u263);
#local absorption_t__u265 = ((-2.5)*absorption_t__u241);
#local absorption_t__u266 = (absorption_t__u77+absorption_t__u265);
#local absorption_t__u267 = (2*absorption_t__u245);
#local absorption_t__u268 = (absorption_t__u266+absorption_t__u267);
#local absorption_t__u269 = ((-0.5)*absorption_t__u262);
#local absorption_t__u270 = (absorption_t__u268+absorption_t__u269);
#local absorption_t__u271 = (absorption_t__u237+absorption_t__u246);
#local absorption_t__u272 = ((-0.5)*absorption_t__u241);
#local absorption_t__u273 = (1.5*absorption_t__u245);
#local absorption_t__u274 = (absorption_t__u272+absorption_t__u273);
#local absorption_t__u275 = ((-1.5)*absorption_t__u262);
#local absorption_t__u276 = (absorption_t__u274+absorption_t__u275);
#local absorption_t__u277 = (0.7*absorption_t__u125);
#local absorption_t__u278 = (absorption_t__u277+absorption_t__u127);
#local absorption_t__u279 = (0.5*absorption_t__u278);
#local absorption_t__u280 = (absorption_t__u276+absorption_t__u279);
#local absorption_t__u281 = ((-2.5)*absorption_t__u245);
#local absorption_t__u282 = (absorption_t__u241+absorption_t__u281);
#local absorption_t__u283 = (2*absorption_t__u262);
#local absorption_t__u284 = (absorption_t__u282+absorption_t__u283);
#local absorption_t__u285 = ((-0.5)*absorption_t__u278);
#local absorption_t__u286 = (absorption_t__u284+absorption_t__u285);
#local absorption_t__u287 = (absorption_t__u272+absorption_t__u263);
#local absorption_t__u288 = (1.5*absorption_t__u262);
#local absorption_t__u289 = (absorption_t__u252+absorption_t__u288);
#local absorption_t__u290 = ((-1.5)*absorption_t__u278);
#local absorption_t__u291 = (absorption_t__u289+absorption_t__u290);
#local absorption_t__u292 = (0.8*absorption_t__u143);
#local absorption_t__u293 = (absorption_t__u292+absorption_t__u145);
#local absorption_t__u294 = (0.5*absorption_t__u293);
#local absorption_t__u295 = (absorption_t__u291+absorption_t__u294);
#local absorption_t__u296 = ((-2.5)*absorption_t__u262);
#local absorption_t__u297 = (absorption_t__u245+absorption_t__u296);
#local absorption_t__u298 = (2*absorption_t__u278);
#local absorption_t__u299 = (absorption_t__u297+absorption_t__u298);
#local absorption_t__u300 = ((-0.5)*absorption_t__u293);
#local absorption_t__u301 = (absorption_t__u299+absorption_t__u300);
#local absorption_t__u302 = (absorption_t__u252+absorption_t__u279);
#local absorption_t__u303 = (1.5*absorption_t__u278);
#local absorption_t__u304 = (absorption_t__u269+absorption_t__u303);
#local absorption_t__u305 = ((-1.5)*absorption_t__u293);
#local absorption_t__u306 = (absorption_t__u304+absorption_t__u305);
#local absorption_t__u307 = (0.8*absorption_t__u161);
#local absorption_t__u308 = (absorption_t__u307+absorption_t__u163);
#local absorption_t__u309 = (0.5*absorption_t__u308);
#local absorption_t__u310 = (absorption_t__u306+absorption_t__u309);
#local absorption_t__u311 = ((-2.5)*absorption_t__u278);
#local absorption_t__u312 = (absorption_t__u262+absorption_t__u311);
#local absorption_t__u313 = (2*absorption_t__u293);
#local absorption_t__u314 = (absorption_t__u312+absorption_t__u313);
#local absorption_t__u315 = ((-0.5)*absorption_t__u308);
#local absorption_t__u316 = (absorption_t__u314+absorption_t__u315);
#local absorption_t__u317 = (absorption_t__u269+absorption_t__u294);
#local absorption_t__u318 = (1.5*absorption_t__u293);
#local absorption_t__u319 = (absorption_t__u285+absorption_t__u318);
#local absorption_t__u320 = ((-1.5)*absorption_t__u308);
#local absorption_t__u321 = (absorption_t__u319+absorption_t__u320);
#local absorption_t__u322 = (0.5*absorption_t__u178);
#local absorption_t__u323 = (absorption_t__u322+absorption_t__u179);
#local absorption_t__u324 = (0.5*absorption_t__u323);
#local absorption_t__u325 = (absorption_t__u321+absorption_t__u324);
#local absorption_t__u326 = ((-2.5)*absorption_t__u293);
#local absorption_t__u327 = (absorption_t__u278+absorption_t__u326);
#local absorption_t__u328 = (2*absorption_t__u308);
#local absorption_t__u329 = (absorption_t__u327+absorption_t__u328);
#local absorption_t__u330 = ((-0.5)*absorption_t__u323);
#local absorption_t__u331 = (absorption_t__u329+absorption_t__u330);
#local absorption_t__u332 = (absorption_t__u285+absorption_t__u309);
#local absorption_t__u333 = (1.5*absorption_t__u308);
#local absorption_t__u334 = (absorption_t__u300+absorption_t__u333);
#local absorption_t__u335 = ((-1.5)*absorption_t__u323);
#local absorption_t__u336 = (absorption_t__u334+absorption_t__u335);
#local absorption_t__u337 = (0.2*absorption_t__u195);
#local absorption_t__u338 = (absorption_t__u337+absorption_t__u197);
#local absorption_t__u339 = (0.5*absorption_t__u338);
#local absorption_t__u340 = (absorption_t__u336+absorption_t__u339);
#local absorption_t__u341 = ((-2.5)*absorption_t__u308);
#local absorption_t__u342 = (absorption_t__u293+absorption_t__u341);
#local absorption_t__u343 = (2*absorption_t__u323);
#local absorption_t__u344 = (absorption_t__u342+absorption_t__u343);
#local absorption_t__u345 = ((-0.5)*absorption_t__u338);
#local absorption_t__u346 = (absorption_t__u344+absorption_t__u345);
#local absorption_t__u347 = (absorption_t__u300+absorption_t__u324);
#local absorption_t__u348 = (1.5*absorption_t__u323);
#local absorption_t__u349 = (absorption_t__u315+absorption_t__u348);
#local absorption_t__u350 = ((-1.5)*absorption_t__u338);
#local absorption_t__u351 = (absorption_t__u349+absorption_t__u350);
#local absorption_t__u352 = (0.5*absorption_t__u215);
#local absorption_t__u353 = (absorption_t__u351+absorption_t__u352);
#local absorption_t__u354 = ((-2.5)*absorption_t__u323);
#local absorption_t__u355 = (absorption_t__u308+absorption_t__u354);
#local absorption_t__u356 = (2*absorption_t__u338);
#local absorption_t__u357 = (absorption_t__u355+absorption_t__u356);
#local absorption_t__u358 = ((-0.5)*absorption_t__u215);
#local absorption_t__u359 = (absorption_t__u357+absorption_t__u358);
#local absorption_t__u360 = (absorption_t__u315+absorption_t__u339);
#local absorption_t__u361 = (1.5*absorption_t__u338);
#local absorption_t__u362 = (absorption_t__u330+absorption_t__u361);
#local absorption_t__u363 = ((-1.5)*absorption_t__u215);
#local absorption_t__u364 = (absorption_t__u362+absorption_t__u363);
#local absorption_t__u365 = (absorption_t__u364+absorption_t__u352);
#local absorption_t__u366 = ((-2.5)*absorption_t__u338);
#local absorption_t__u367 = (absorption_t__u323+absorption_t__u366);
#local absorption_t__u368 = (2*absorption_t__u215);
#local absorption_t__u369 = (absorption_t__u367+absorption_t__u368);
#local absorption_t__u370 = (absorption_t__u369+absorption_t__u358);
#local absorption_t__u371 = (absorption_t__u330+absorption_t__u352);
#local absorption_t__u372 = (0.3*absorption_t__u75);
#local absorption_t__u373 = (0.05*absorption_t__u74);
#local absorption_t__u374 = (absorption_t__u372+absorption_t__u373);
#local absorption_t__u375 = ((-0.5)*absorption_t__u374);
#local absorption_t__u376 = (1.5*absorption_t__u374);
#local absorption_t__u377 = (absorption_t__u375+absorption_t__u376);
#local absorption_t__u378 = (0.6*absorption_t__u83);
#local absorption_t__u379 = (0.06*absorption_t__u82);
#local absorption_t__u380 = (absorption_t__u378+absorption_t__u379);
#local absorption_t__u381 = ((-1.5)*absorption_t__u380);
#local absorption_t__u382 = (absorption_t__u377+absorption_t__u381);
#local absorption_t__u383 = (0.8*absorption_t__u90);
#local absorption_t__u384 = (0.07*absorption_t__u89);
#local absorption_t__u385 = (absorption_t__u383+absorption_t__u384);
#local absorption_t__u386 = (0.5*absorption_t__u385);
#local absorption_t__u387 = (absorption_t__u382+absorption_t__u386);
#local absorption_t__u388 = ((-2.5)*absorption_t__u374);
#local absorption_t__u389 = (absorption_t__u374+absorption_t__u388);
#local absorption_t__u390 = (2*absorption_t__u380);
#local absorption_t__u391 = (absorption_t__u389+absorption_t__u390);
#local absorption_t__u392 = ((-0.5)*absorption_t__u385);
#local absorption_t__u393 = (absorption_t__u391+absorption_t__u392);
#local absorption_t__u394 = (0.5*absorption_t__u380);
#local absorption_t__u395 = (absorption_t__u375+absorption_t__u394);
#local absorption_t__u396 = (1.5*absorption_t__u380);
#local absorption_t__u397 = (absorption_t__u375+absorption_t__u396);
#local absorption_t__u398 = ((-1.5)*absorption_t__u385);
#local absorption_t__u399 = (absorption_t__u397+absorption_t__u398);
#local absorption_t__u400 = (0.7*absorption_t__u260);
#local absorption_t__u401 = (0.08*absorption_t__u108);
#local absorption_t__u402 = (absorption_t__u400+absorption_t__u401);
#local absorption_t__u403 = (0.5*absorption_t__u402);
#local absorption_t__u404 = (absorption_t__u399+absorption_t__u403);
#local absorption_t__u405 = ((-2.5)*absorption_t__u380);
#local absorption_t__u406 = (absorption_t__u374+absorption_t__u405);
#local absorption_t__u407 = (2*absorption_t__u385);
#local absorption_t__u408 = (absorption_t__u406+absorption_t__u407);
#local absorption_t__u409 = ((-0.5)*absorption_t__u402);
#local absorption_t__u410 = (absorption_t__u408+absorption_t__u409);
#local absorption_t__u411 = (absorption_t__u375+absorption_t__u386);
#local absorption_t__u412 = ((-0.5)*absorption_t__u380);
#local absorption_t__u413 = (1.5*absorption_t__u385);
#local absorption_t__u414 = (absorption_t__u412+absorption_t__u413);
#local absorption_t__u415 = ((-1.5)*absorption_t__u402);
#local absorption_t__u416 = (absorption_t__u414+absorption_t__u415);
#local absorption_t__u417 = (0.3*absorption_t__u125);
#local absorption_t__u418 = (0.09*absorption_t__u124);
#local absorption_t__u419 = (absorption_t__u417+absorption_t__u418);
#local absorption_t__u420 = (0.5*absorption_t__u419);
#local absorption_t__u421 = (absorption_t__u416+absorption_t__u420);
#local absorption_t__u422 = ((-2.5)*absorption_t__u385);
#local absorption_t__u423 = (absorption_t__u380+absorption_t__u422);
#local absorption_t__u424 = (2*absorption_t__u402);
#local absorption_t__u425 = (absorption_t__u423+absorption_t__u424);
#local absorption_t__u426 = ((-0.5)*absorption_t__u419);
#local absorption_t__u427 = (absorption_t__u425+absorption_t__u426);
#local absorption_t__u428 = (absorption_t__u412+absorption_t__u403);
#local absorption_t__u429 = (1.5*absorption_t__u402);
#local absorption_t__u430 = (absorption_t__u392+absorption_t__u429);
#local absorption_t__u431 = ((-1.5)*absorption_t__u419);
#local absorption_t__u432 = (absorption_t__u430+absorption_t__u431);
#local absorption_t__u433 = (0.1*absorption_t__u143);
#local absorption_t__u434 = (0.1*absorption_t__u142);
#local absorption_t__u435 = (absorption_t__u433+absorption_t__u434);
#local absorption_t__u436 = (0.5*absorption_t__u435);
#local absorption_t__u437 = (absorption_t__u432+absorption_t__u436);
#local absorption_t__u438 = ((-2.5)*absorption_t__u402);
#local absorption_t__u439 = (absorption_t__u385+absorption_t__u438);
#local absorption_t__u440 = (2*absorption_t__u419);
#local absorption_t__u441 = (absorption_t__u439+absorption_t__u440);
#local absorption_t__u442 = ((-0.5)*absorption_t__u435);
#local absorption_t__u443 = (absorption_t__u441+absorption_t__u442);
#local absorption_t__u444 = (absorption_t__u392+absorption_t__u420);
#local absorption_t__u445 = (1.5*absorption_t__u419);
#local absorption_t__u446 = (absorption_t__u409+absorption_t__u445);
#local absorption_t__u447 = ((-1.5)*absorption_t__u435);
#local absorption_t__u448 = (absorption_t__u446+absorption_t__u447);
#local absorption_t__u449 = (0.1*absorption_t__u161);
#local absorption_t__u450 = (0.11*absorption_t__u160);
#local absorption_t__u451 = (absorption_t__u449+absorption_t__u450);
#local absorption_t__u452 = (0.5*absorption_t__u451);
#local absorption_t__u453 = (absorption_t__u448+absorption_t__u452);
#local absorption_t__u454 = ((-2.5)*absorption_t__u419);
#local absorption_t__u455 = (absorption_t__u402+absorption_t__u454);
#local absorption_t__u456 = (2*absorption_t__u435);
#local absorption_t__u457 = (absorption_t__u455+absorption_t__u456);
#local absorption_t__u458 = ((-0.5)*absorption_t__u451);
#local absorption_t__u459 = (absorption_t__u457+absorption_t__u458);
#local absorption_t__u460 = (absorption_t__u409+absorption_t__u436);
#local absorption_t__u461 = (1.5*absorption_t__u435);
#local absorption_t__u462 = (absorption_t__u426+absorption_t__u461);
#local absorption_t__u463 = ((-1.5)*absorption_t__u451);
#local absorption_t__u464 = (absorption_t__u462+absorption_t__u463);
#local absorption_t__u465 = (0.12*absorption_t__u73);
#local absorption_t__u466 = (0.5*absorption_t__u465);
#local absorption_t__u467 = (absorption_t__u464+absorption_t__u466);
#local absorption_t__u468 = ((-2.5)*absorption_t__u435);
#local absorption_t__u469 = (absorption_t__u419+absorption_t__u468);
#local absorption_t__u470 = (2*absorption_t__u451);
#local absorption_t__u471 = (absorption_t__u469+absorption_t__u470);
#local absorption_t__u472 = ((-0.5)*absorption_t__u465);
#local absorption_t__u473 = (absorption_t__u471+absorption_t__u472);
#local absorption_t__u474 = (absorption_t__u426+absorption_t__u452);
#local absorption_t__u475 = (1.5*absorption_t__u451);
#local absorption_t__u476 = (absorption_t__u442+absorption_t__u475);
#local absorption_t__u477 = ((-1.5)*absorption_t__u465);
#local absorption_t__u478 = (absorption_t__u476+absorption_t__u477);
#local absorption_t__u479 = (0.1*absorption_t__u195);
#local absorption_t__u480 = (0.13*absorption_t__u194);
#local absorption_t__u481 = (absorption_t__u479+absorption_t__u480);
#local absorption_t__u482 = (0.5*absorption_t__u481);
#local absorption_t__u483 = (absorption_t__u478+absorption_t__u482);
#local absorption_t__u484 = ((-2.5)*absorption_t__u451);
#local absorption_t__u485 = (absorption_t__u435+absorption_t__u484);
#local absorption_t__u486 = (2*absorption_t__u465);
#local absorption_t__u487 = (absorption_t__u485+absorption_t__u486);
#local absorption_t__u488 = ((-0.5)*absorption_t__u481);
#local absorption_t__u489 = (absorption_t__u487+absorption_t__u488);
#local absorption_t__u490 = (absorption_t__u442+absorption_t__u466);
#local absorption_t__u491 = (1.5*absorption_t__u465);
#local absorption_t__u492 = (absorption_t__u458+absorption_t__u491);
#local absorption_t__u493 = ((-1.5)*absorption_t__u481);
#local absorption_t__u494 = (absorption_t__u492+absorption_t__u493);
#local absorption_t__u495 = (0.2*absorption_t__u213);
#local absorption_t__u496 = (0.14*absorption_t__u212);
#local absorption_t__u497 = (absorption_t__u495+absorption_t__u496);
#local absorption_t__u498 = (0.5*absorption_t__u497);
#local absorption_t__u499 = (absorption_t__u494+absorption_t__u498);
#local absorption_t__u500 = ((-2.5)*absorption_t__u465);
#local absorption_t__u501 = (absorption_t__u451+absorption_t__u500);
#local absorption_t__u502 = (2*absorption_t__u481);
#local absorption_t__u503 = (absorption_t__u501+absorption_t__u502);
#local absorption_t__u504 = ((-0.5)*absorption_t__u497);
#local absorption_t__u505 = (absorption_t__u503+absorption_t__u504);
#local absorption_t__u506 = (absorption_t__u458+absorption_t__u482);
#local absorption_t__u507 = (1.5*absorption_t__u481);
#local absorption_t__u508 = (absorption_t__u472+absorption_t__u507);
#local absorption_t__u509 = ((-1.5)*absorption_t__u497);
#local absorption_t__u510 = (absorption_t__u508+absorption_t__u509);
#local absorption_t__u511 = (absorption_t__u510+absorption_t__u498);
#local absorption_t__u512 = ((-2.5)*absorption_t__u481);
#local absorption_t__u513 = (absorption_t__u465+absorption_t__u512);
#local absorption_t__u514 = (2*absorption_t__u497);
#local absorption_t__u515 = (absorption_t__u513+absorption_t__u514);
#local absorption_t__u516 = (absorption_t__u515+absorption_t__u504);
#local absorption_t__u517 = (absorption_t__u472+absorption_t__u498);
// texture value
#local absorption_t__c518 = function(absorption_t__a1, absorption_t__a2, absorption_t__a3) {
  (((((((absorption_t__sn0(absorption_t__a1,absorption_t__a2,absorption_t__a3,
      0)+(absorption_t__sn0((absorption_t__a1*2),(absorption_t__a2*2),(absorption_t__a3*2),
      1)*0.5))+(absorption_t__sn0((absorption_t__a1*4),(absorption_t__a2*4),(absorption_t__a3*4),
      2)*0.25))+(absorption_t__sn0((absorption_t__a1*8),(absorption_t__a2*8),(absorption_t__a3*8),
      3)*0.125))+(absorption_t__sn0((absorption_t__a1*16),(absorption_t__a2*16),(absorption_t__a3*16),
      4)*0.0625))+(absorption_t__sn0((absorption_t__a1*32),(absorption_t__a2*32),(absorption_t__a3*32),
      5)*0.03125))*0.7)+0.5)
}
#local absorption_t__value = function(x, y, z) {
  absorption_t__c518(((x*3)+0.2),
  ((y*3)+0.4),
  ((z*3)+0.37))
}
// colour channel
#local absorption_t__c521 = function(absorption_t__a1, absorption_t__a2) {
  select((absorption_t__a2-4),select((absorption_t__a2-2),select((absorption_t__a2-1),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u95)+absorption_t__u101)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u103)*(absorption_t__a1-absorption_t__a2))+absorption_t__u78),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u111)+absorption_t__u117)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u118)*(absorption_t__a1-absorption_t__a2))+absorption_t__u86)),
      select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u130)+absorption_t__u136)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u137)*(absorption_t__a1-absorption_t__a2))+absorption_t__u93),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u148)+absorption_t__u154)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u155)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u109))),select((absorption_t__a2-6),select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u166)+absorption_t__u172)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u173)*(absorption_t__a1-absorption_t__a2))+absorption_t__u128),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u182)+absorption_t__u188)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u189)*(absorption_t__a1-absorption_t__a2))+absorption_t__u146)),
      select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u200)+absorption_t__u206)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u207)*(absorption_t__a1-absorption_t__a2))+absorption_t__u164),
      select((absorption_t__a2-8),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u218)+absorption_t__u224)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u225)*(absorption_t__a1-absorption_t__a2))+absorption_t__u180),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u230)+absorption_t__u235)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u236)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u198)))))
}
#local absorption_t__c520 = function(absorption_t__a1) {
  absorption_t__c521(absorption_t__a1,
  min(floor(absorption_t__a1),8))
}
#local absorption_t__c519 = function(absorption_t__a1) {
  absorption_t__c520((min(max(absorption_t__a1,0),1)*9))
}
#local absorption_t__r = function(x, y, z) {
  absorption_t__c519(absorption_t__value(x,y,z))
}
// colour channel
#local absorption_t__c524 = function(absorption_t__a1, absorption_t__a2) {
  select((absorption_t__a2-4),select((absorption_t__a2-2),select((absorption_t__a2-1),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u247)+absorption_t__u253)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u255)*(absorption_t__a1-absorption_t__a2))+absorption_t__u77),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u264)+absorption_t__u270)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u271)*(absorption_t__a1-absorption_t__a2))+absorption_t__u241)),
      select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u280)+absorption_t__u286)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u287)*(absorption_t__a1-absorption_t__a2))+absorption_t__u245),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u295)+absorption_t__u301)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u302)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u262))),select((absorption_t__a2-6),select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u310)+absorption_t__u316)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u317)*(absorption_t__a1-absorption_t__a2))+absorption_t__u278),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u325)+absorption_t__u331)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u332)*(absorption_t__a1-absorption_t__a2))+absorption_t__u293)),
      select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u340)+absorption_t__u346)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u347)*(absorption_t__a1-absorption_t__a2))+absorption_t__u308),
      select((absorption_t__a2-8),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u353)+absorption_t__u359)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u360)*(absorption_t__a1-absorption_t__a2))+absorption_t__u323),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u365)+absorption_t__u370)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u371)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u338)))))
}
#local absorption_t__c523 = function(absorption_t__a1) {
  absorption_t__c524(absorption_t__a1,
  min(floor(absorption_t__a1),8))
}
#local absorption_t__c522 = function(absorption_t__a1) {
  absorption_t__c523((min(max(absorption_t__a1,0),1)*9))
}
#local absorption_t__g = function(x, y, z) {
  absorption_t__c522(absorption_t__value(x,y,z))
}
// colour channel
#local absorption_t__c527 = function(absorption_t__a1, absorption_t__a2) {
  select((absorption_t__a2-4),select((absorption_t__a2-2),select((absorption_t__a2-1),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u387)+absorption_t__u393)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u395)*(absorption_t__a1-absorption_t__a2))+absorption_t__u374),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u404)+absorption_t__u410)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u411)*(absorption_t__a1-absorption_t__a2))+absorption_t__u380)),
      select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u421)+absorption_t__u427)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u428)*(absorption_t__a1-absorption_t__a2))+absorption_t__u385),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u437)+absorption_t__u443)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u444)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u402))),select((absorption_t__a2-6),select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u453)+absorption_t__u459)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u460)*(absorption_t__a1-absorption_t__a2))+absorption_t__u419),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u467)+absorption_t__u473)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u474)*(absorption_t__a1-absorption_t__a2))+absorption_t__u435)),
      select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u483)+absorption_t__u489)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u490)*(absorption_t__a1-absorption_t__a2))+absorption_t__u451),
      select((absorption_t__a2-8),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u499)+absorption_t__u505)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u506)*(absorption_t__a1-absorption_t__a2))+absorption_t__u465),
      (((((((absorption_t__a1-absorption_t__a2)*absorption_t__u511)+absorption_t__u516)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u517)*(
      absorption_t__a1-absorption_t__a2))+absorption_t__u481)))))
}
#local absorption_t__c526 = function(absorption_t__a1) {
  absorption_t__c527(absorption_t__a1,
  min(floor(absorption_t__a1),8))
}
#local absorption_t__c525 = function(absorption_t__a1) {
  absorption_t__c526((min(max(absorption_t__a1,0),1)*9))
}
#local absorption_t__b = function(x, y, z) {
  absorption_t__c525(absorption_t__value(x,y,z))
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
#ifdef (ntime) absorption_t__at(ntime, 8) #else absorption_t__at(0, 8) #end
#end
