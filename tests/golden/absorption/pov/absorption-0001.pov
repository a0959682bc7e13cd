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
      (((((((absorption_t__a1-absorption_t__a2)*(-0.14664601288975235))+0.195322255869464)*(
      absorption_t__a1-absorption_t__a2))+0.04867624297971168)*(
      absorption_t__a1-absorption_t__a2))+0.09901234567901235),
      (((((((absorption_t__a1-absorption_t__a2)*0.09997815869922969)+(-0.19794792860927027))*(
      absorption_t__a1-absorption_t__a2))+(-0.0006172839506172756))*(
      absorption_t__a1-absorption_t__a2))+0.1963648316384357)),select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*0.09145077638197974)+(-0.08944238759279072))*(
      absorption_t__a1-absorption_t__a2))+(-0.0965786650714689))*(
      absorption_t__a1-absorption_t__a2))+0.0977777777777778),
      (((((((absorption_t__a1-absorption_t__a2)*0.06689579923351682)+0.02656336593765196)*(
      absorption_t__a1-absorption_t__a2))+(-0.0011111111111111183))*(
      absorption_t__a1-absorption_t__a2))+0.0032075014954979207))),select((absorption_t__a2-6),
      select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.26948454780629033))+0.4298395122109759)*(
      absorption_t__a1-absorption_t__a2))+0.25270301846474325)*(
      absorption_t__a1-absorption_t__a2))+0.09555555555555556),
      (((((((absorption_t__a1-absorption_t__a2)*0.008357331456226413)+(-0.11748691485783103))*(
      absorption_t__a1-absorption_t__a2))+0.30392839946782413)*(
      absorption_t__a1-absorption_t__a2))+0.5086135384249844)),select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*0.020426539815525446)+(-0.12119879176090353))*(
      absorption_t__a1-absorption_t__a2))+0.0940265641208412)*(absorption_t__a1-absorption_t__a2))+0.7034123544912038),
      select((absorption_t__a2-8),
      (((((((absorption_t__a1-absorption_t__a2)*0.07913116146982249)+(-0.15947687359967513))*(
      absorption_t__a1-absorption_t__a2))+(-0.0870913999543898))*(
      absorption_t__a1-absorption_t__a2))+0.6966666666666668),
      (((((((absorption_t__a1-absorption_t__a2)*0.08614765736218202)+(-0.08736220802221253))*(
      absorption_t__a1-absorption_t__a2))+(-0.16865166274427298))*(
      absorption_t__a1-absorption_t__a2))+0.5292295545824242)))))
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
      (((((((absorption_t__a1-absorption_t__a2)*(-0.0023226501877193495))+0.0514507763819797)*(
      absorption_t__a1-absorption_t__a2))+0.049128126194260366)*(
      absorption_t__a1-absorption_t__a2))+0.00024691358024691353),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.005565521617766189))+0.05237099762430719)*(
      absorption_t__a1-absorption_t__a2))+0.14506172839506173)*(
      absorption_t__a1-absorption_t__a2))+0.09850316596876764)),select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.14632780830866798))+0.1875677626974428)*(
      absorption_t__a1-absorption_t__a2))+0.23310715879037758)*(absorption_t__a1-absorption_t__a2))+0.2903703703703704),
      (((((((absorption_t__a1-absorption_t__a2)*0.09562174741919838)+(-0.20070960133909166))*(
      absorption_t__a1-absorption_t__a2))+0.16925925925925922)*(
      absorption_t__a1-absorption_t__a2))+0.5647174835495228))),select((absorption_t__a2-6),select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.03652430148070979))+0.027058194980015104)*(
      absorption_t__a1-absorption_t__a2))+0.05470529883867126)*(absorption_t__a1-absorption_t__a2))+0.6288888888888888),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.06266534234052862))+0.016674934359124094)*(
      absorption_t__a1-absorption_t__a2))+(-0.0007512156434281159))*(
      absorption_t__a1-absorption_t__a2))+0.6741280812268653)),select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*0.13584249295101758)+(-0.244498243272951))*(
      absorption_t__a1-absorption_t__a2))+(-0.15539737394676595))*(
      absorption_t__a1-absorption_t__a2))+0.6273864576020326),select((absorption_t__a2-8),
      (((((((absorption_t__a1-absorption_t__a2)*0.03258049452020872)+(-0.00539375189112417))*(
      absorption_t__a1-absorption_t__a2))+(-0.23686638163961476))*(
      absorption_t__a1-absorption_t__a2))+0.3633333333333334),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.014694654793320973))+0.07446189194261402)*(
      absorption_t__a1-absorption_t__a2))+(-0.14991240186123728))*(
      absorption_t__a1-absorption_t__a2))+0.15365369432280304)))))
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
      (((((((absorption_t__a1-absorption_t__a2)*(-0.19928443019591624))+0.345054137380563)*(
      absorption_t__a1-absorption_t__a2))+0.14576970718464696)*(
      absorption_t__a1-absorption_t__a2))+0.29691358024691356),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.09510825191567718))+0.04159352890440826)*(
      absorption_t__a1-absorption_t__a2))+0.23802469135802476)*(
      absorption_t__a1-absorption_t__a2))+0.5884529946162075)),select((absorption_t__a2-3),
      (((((((absorption_t__a1-absorption_t__a2)*0.013210808285935599)+(-0.16183378321288236))*(
      absorption_t__a1-absorption_t__a2))+0.03588699341980911)*(absorption_t__a1-absorption_t__a2))+0.7729629629629631),
      (((((((absorption_t__a1-absorption_t__a2)*0.23885899070225697)+(-0.3742711573432678))*(
      absorption_t__a1-absorption_t__a2))+(-0.2481481481481482))*(
      absorption_t__a1-absorption_t__a2))+0.6602269814558257))),select((absorption_t__a2-6),select((absorption_t__a2-5),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.0139147855723714))+0.11736160963361762)*(
      absorption_t__a1-absorption_t__a2))+(-0.28011349072791286))*(
      absorption_t__a1-absorption_t__a2))+0.27666666666666667),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.12192944879995765))+0.21146148728883243)*(
      absorption_t__a1-absorption_t__a2))+(-0.0871346281777919))*(absorption_t__a1-absorption_t__a2))+0.1)),
      select((absorption_t__a2-7),
      (((((((absorption_t__a1-absorption_t__a2)*0.10054806131820389)+(-0.13294547162928674))*(
      absorption_t__a1-absorption_t__a2))+(-0.030000000000000006))*(
      absorption_t__a1-absorption_t__a2))+0.10239741031108288),select((absorption_t__a2-8),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.07937505078596888))+0.14752570179308988)*(
      absorption_t__a1-absorption_t__a2))+0.005753240696038116)*(
      absorption_t__a1-absorption_t__a2))+0.039999999999999994),
      (((((((absorption_t__a1-absorption_t__a2)*(-0.0145031462938838))+0.003278746515035902)*(
      absorption_t__a1-absorption_t__a2))+0.06267949192431124)*(
      absorption_t__a1-absorption_t__a2))+0.11390389170315911)))))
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
