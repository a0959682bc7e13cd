// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
// time folded: the frame at t = 0.3333333333333333
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare ta_c71 = function(ta_a1, ta_a2, ta_a3) {
  (0.96*(ta_a1+(ta_a2*(ta_a3-ta_a1))))
}
#declare ta_c70 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c71((ta_a2+(ta_a3*(ta_a4-ta_a2))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a5+(ta_a3*(ta_a6-ta_a5))))
}
#declare ta_c69 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11) {
  ta_c70(ta_a2,
  (ta_a3+(ta_a4*(ta_a5-ta_a3))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a6+(ta_a4*(ta_a7-ta_a6))),
  (ta_a8+(ta_a4*(ta_a9-ta_a8))),
  (ta_a10+(ta_a4*(ta_a11-ta_a10))))
}
#declare ta_c68 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11) {
  ta_c69(ta_a3,
  ta_a4,
  select((ta_a1-7),select((ta_a1-3),select((ta_a1-1),(ta_a2+ta_a3),((-ta_a2)+ta_a3),(ta_a2-ta_a3)),((-ta_a2)-ta_a3),select((ta_a1-5),(ta_a2+ta_a4),((-ta_a2)+ta_a4),(ta_a2-ta_a4))),((-ta_a2)-ta_a4),select((ta_a1-11),select((ta_a1-9),(ta_a3+ta_a4),((-ta_a3)+ta_a4),(ta_a3-ta_a4)),((-ta_a3)-ta_a4),select((ta_a1-13),(ta_a2+ta_a3),((-ta_a3)+ta_a4),select((ta_a1-15),((-ta_a2)+ta_a3),((-ta_a3)-ta_a4))))),
  (((ta_a2*ta_a2)*ta_a2)*((ta_a2*((ta_a2*6)-15))+10)),
  select((ta_a5-7),select((ta_a5-3),select((ta_a5-1),((ta_a2-1)+ta_a3),((-(ta_a2-1))+ta_a3),((ta_a2-1)-ta_a3)),((-(ta_a2-1))-ta_a3),select((ta_a5-5),((ta_a2-1)+ta_a4),((-(ta_a2-1))+ta_a4),((ta_a2-1)-ta_a4))),((-(ta_a2-1))-ta_a4),select((ta_a5-11),select((ta_a5-9),(ta_a3+ta_a4),((-ta_a3)+ta_a4),(ta_a3-ta_a4)),((-ta_a3)-ta_a4),select((ta_a5-13),((ta_a2-1)+ta_a3),((-ta_a3)+ta_a4),select((ta_a5-15),((-(ta_a2-1))+ta_a3),((-ta_a3)-ta_a4))))),
  select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),(ta_a2+(ta_a3-1)),((-ta_a2)+(ta_a3-1)),(ta_a2-(ta_a3-1))),((-ta_a2)-(ta_a3-1)),select((ta_a6-5),(ta_a2+ta_a4),((-ta_a2)+ta_a4),(ta_a2-ta_a4))),((-ta_a2)-ta_a4),select((ta_a6-11),select((ta_a6-9),((ta_a3-1)+ta_a4),((-(ta_a3-1))+ta_a4),((ta_a3-1)-ta_a4)),((-(ta_a3-1))-ta_a4),select((ta_a6-13),(ta_a2+(ta_a3-1)),((-(ta_a3-1))+ta_a4),select((ta_a6-15),((-ta_a2)+(ta_a3-1)),((-(ta_a3-1))-ta_a4))))),
  select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),((ta_a2-1)+(ta_a3-1)),((-(ta_a2-1))+(ta_a3-1)),((ta_a2-1)-(ta_a3-1))),((-(ta_a2-1))-(ta_a3-1)),select((ta_a7-5),((ta_a2-1)+ta_a4),((-(ta_a2-1))+ta_a4),((ta_a2-1)-ta_a4))),((-(ta_a2-1))-ta_a4),select((ta_a7-11),select((ta_a7-9),((ta_a3-1)+ta_a4),((-(ta_a3-1))+ta_a4),((ta_a3-1)-ta_a4)),((-(ta_a3-1))-ta_a4),select((ta_a7-13),((ta_a2-1)+(ta_a3-1)),((-(ta_a3-1))+ta_a4),select((ta_a7-15),((-(ta_a2-1))+(ta_a3-1)),((-(ta_a3-1))-ta_a4))))),
  select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),(ta_a2+ta_a3),((-ta_a2)+ta_a3),(ta_a2-ta_a3)),((-ta_a2)-ta_a3),select((ta_a8-5),(ta_a2+(ta_a4-1)),((-ta_a2)+(ta_a4-1)),(ta_a2-(ta_a4-1)))),((-ta_a2)-(ta_a4-1)),select((ta_a8-11),select((ta_a8-9),(ta_a3+(ta_a4-1)),((-ta_a3)+(ta_a4-1)),(ta_a3-(ta_a4-1))),((-ta_a3)-(ta_a4-1)),select((ta_a8-13),(ta_a2+ta_a3),((-ta_a3)+(ta_a4-1)),select((ta_a8-15),((-ta_a2)+ta_a3),((-ta_a3)-(ta_a4-1)))))),
  select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),((ta_a2-1)+ta_a3),((-(ta_a2-1))+ta_a3),((ta_a2-1)-ta_a3)),((-(ta_a2-1))-ta_a3),select((ta_a9-5),((ta_a2-1)+(ta_a4-1)),((-(ta_a2-1))+(ta_a4-1)),((ta_a2-1)-(ta_a4-1)))),((-(ta_a2-1))-(ta_a4-1)),select((ta_a9-11),select((ta_a9-9),(ta_a3+(ta_a4-1)),((-ta_a3)+(ta_a4-1)),(ta_a3-(ta_a4-1))),((-ta_a3)-(ta_a4-1)),select((ta_a9-13),((ta_a2-1)+ta_a3),((-ta_a3)+(ta_a4-1)),select((ta_a9-15),((-(ta_a2-1))+ta_a3),((-ta_a3)-(ta_a4-1)))))),
  select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),(ta_a2+(ta_a3-1)),((-ta_a2)+(ta_a3-1)),(ta_a2-(ta_a3-1))),((-ta_a2)-(ta_a3-1)),select((ta_a10-5),(ta_a2+(ta_a4-1)),((-ta_a2)+(ta_a4-1)),(ta_a2-(ta_a4-1)))),((-ta_a2)-(ta_a4-1)),select((ta_a10-11),select((ta_a10-9),((ta_a3-1)+(ta_a4-1)),((-(ta_a3-1))+(ta_a4-1)),((ta_a3-1)-(ta_a4-1))),((-(ta_a3-1))-(ta_a4-1)),select((ta_a10-13),(ta_a2+(ta_a3-1)),((-(ta_a3-1))+(ta_a4-1)),select((ta_a10-15),((-ta_a2)+(ta_a3-1)),((-(ta_a3-1))-(ta_a4-1)))))),
  select((ta_a11-7),select((ta_a11-3),select((ta_a11-1),((ta_a2-1)+(ta_a3-1)),((-(ta_a2-1))+(ta_a3-1)),((ta_a2-1)-(ta_a3-1))),((-(ta_a2-1))-(ta_a3-1)),select((ta_a11-5),((ta_a2-1)+(ta_a4-1)),((-(ta_a2-1))+(ta_a4-1)),((ta_a2-1)-(ta_a4-1)))),((-(ta_a2-1))-(ta_a4-1)),select((ta_a11-11),select((ta_a11-9),((ta_a3-1)+(ta_a4-1)),((-(ta_a3-1))+(ta_a4-1)),((ta_a3-1)-(ta_a4-1))),((-(ta_a3-1))-(ta_a4-1)),select((ta_a11-13),((ta_a2-1)+(ta_a3-1)),((-(ta_a3-1))+(ta_a4-1)),select((ta_a11-15),((-(ta_a2-1))+(ta_a3-1)),((-(ta_a3-1))-(ta_a4-1)))))))
}
#declare ta_c67 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7) {
  ta_c68(mod(mod((((34*ta_a1)+10)*ta_a1),289),16),
  ta_a2,
  ta_a3,
  ta_a4,
  mod(mod((((34*ta_a5)+10)*ta_a5),289),16),
  mod(mod((((34*ta_a6)+10)*ta_a6),289),16),
  mod(mod((((34*ta_a7)+10)*ta_a7),289),16),
  mod(mod((((34*ta_a1)+44)*(ta_a1+1)),289),16),
  mod(mod((((34*ta_a5)+44)*(ta_a5+1)),289),16),
  mod(mod((((34*ta_a6)+44)*(ta_a6+1)),289),16),
  mod(mod((((34*ta_a7)+44)*(ta_a7+1)),289),16))
}
#declare ta_c66 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c67((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  (mod((((34*ta_a6)+10)*ta_a6),289)+ta_a2),
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2),
  (mod((((34*ta_a6)+44)*(ta_a6+1)),289)+ta_a2))
}
#declare ta_c65 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c66((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  ta_a6,
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2))
}
#declare ta_sn0 = function(ta_a1, ta_a2, ta_a3, ta_a4) {
  ta_c65(mod((floor(ta_a1)+ta_a4),289),
  mod((floor(ta_a2)+ta_a4),289),
  mod((floor(ta_a3)+ta_a4),289),
  (ta_a1-floor(ta_a1)),
  (ta_a2-floor(ta_a2)),
  (ta_a3-floor(ta_a3)))
}
// texture value
#declare ta_c72 = function(ta_a1, ta_a2, ta_a3) {
  (0.5+(0.7*(((((ta_sn0(ta_a1,ta_a2,ta_a3,0)+(0.5*ta_sn0((ta_a1*2),(ta_a2*2),(ta_a3*2),1)))+(0.25*ta_sn0((ta_a1*4),(ta_a2*4),(ta_a3*4),2)))+(0.125*ta_sn0((ta_a1*8),(ta_a2*8),(ta_a3*8),3)))+(0.0625*ta_sn0((ta_a1*16),(ta_a2*16),(ta_a3*16),4)))+(0.03125*ta_sn0((ta_a1*32),(ta_a2*32),(ta_a3*32),5)))))
}
#declare ta_value = function(x, y, z) {
  ta_c72(((x*3)+0.2),
  ((y*3)+0.4),
  ((z*3)+0.37))
}
// colour channel
#declare ta_c75 = function(ta_a1, ta_a2) {
  select((ta_a2-4),select((ta_a2-2),select((ta_a2-1),(((((((-0.14664601288975235)*(ta_a1-ta_a2))+0.195322255869464)*(ta_a1-ta_a2))+0.04867624297971168)*(ta_a1-ta_a2))+0.09901234567901235),((((((0.09997815869922969*(ta_a1-ta_a2))+(-0.19794792860927027))*(ta_a1-ta_a2))+(-0.0006172839506172756))*(ta_a1-ta_a2))+0.1963648316384357)),select((ta_a2-3),((((((0.09145077638197974*(ta_a1-ta_a2))+(-0.08944238759279072))*(ta_a1-ta_a2))+(-0.0965786650714689))*(ta_a1-ta_a2))+0.0977777777777778),((((((0.06689579923351682*(ta_a1-ta_a2))+0.02656336593765196)*(ta_a1-ta_a2))+(-0.0011111111111111183))*(ta_a1-ta_a2))+0.0032075014954979207))),select((ta_a2-6),select((ta_a2-5),(((((((-0.26948454780629033)*(ta_a1-ta_a2))+0.4298395122109759)*(ta_a1-ta_a2))+0.25270301846474325)*(ta_a1-ta_a2))+0.09555555555555556),((((((0.008357331456226413*(ta_a1-ta_a2))+(-0.11748691485783103))*(ta_a1-ta_a2))+0.30392839946782413)*(ta_a1-ta_a2))+0.5086135384249844)),select((ta_a2-7),((((((0.020426539815525446*(ta_a1-ta_a2))+(-0.12119879176090353))*(ta_a1-ta_a2))+0.0940265641208412)*(ta_a1-ta_a2))+0.7034123544912038),select((ta_a2-8),((((((0.07913116146982249*(ta_a1-ta_a2))+(-0.15947687359967513))*(ta_a1-ta_a2))+(-0.0870913999543898))*(ta_a1-ta_a2))+0.6966666666666668),((((((0.08614765736218202*(ta_a1-ta_a2))+(-0.08736220802221253))*(ta_a1-ta_a2))+(-0.16865166274427298))*(ta_a1-ta_a2))+0.5292295545824242)))))
}
#declare ta_c74 = function(ta_a1) {
  ta_c75(ta_a1,
  min(floor(ta_a1),8))
}
#declare ta_c73 = function(ta_a1) {
  ta_c74((9*min(max(ta_a1,0),1)))
}
#declare ta_r = function(x, y, z) {
  ta_c73(ta_value(x,y,z))
}
// colour channel
#declare ta_c78 = function(ta_a1, ta_a2) {
  select((ta_a2-4),select((ta_a2-2),select((ta_a2-1),(((((((-0.0023226501877193495)*(ta_a1-ta_a2))+0.0514507763819797)*(ta_a1-ta_a2))+0.049128126194260366)*(ta_a1-ta_a2))+0.00024691358024691353),(((((((-0.005565521617766189)*(ta_a1-ta_a2))+0.05237099762430719)*(ta_a1-ta_a2))+0.14506172839506173)*(ta_a1-ta_a2))+0.09850316596876764)),select((ta_a2-3),(((((((-0.14632780830866798)*(ta_a1-ta_a2))+0.1875677626974428)*(ta_a1-ta_a2))+0.23310715879037758)*(ta_a1-ta_a2))+0.2903703703703704),((((((0.09562174741919838*(ta_a1-ta_a2))+(-0.20070960133909166))*(ta_a1-ta_a2))+0.16925925925925922)*(ta_a1-ta_a2))+0.5647174835495228))),select((ta_a2-6),select((ta_a2-5),(((((((-0.03652430148070979)*(ta_a1-ta_a2))+0.027058194980015104)*(ta_a1-ta_a2))+0.05470529883867126)*(ta_a1-ta_a2))+0.6288888888888888),(((((((-0.06266534234052862)*(ta_a1-ta_a2))+0.016674934359124094)*(ta_a1-ta_a2))+(-0.0007512156434281159))*(ta_a1-ta_a2))+0.6741280812268653)),select((ta_a2-7),((((((0.13584249295101758*(ta_a1-ta_a2))+(-0.244498243272951))*(ta_a1-ta_a2))+(-0.15539737394676595))*(ta_a1-ta_a2))+0.6273864576020326),select((ta_a2-8),((((((0.03258049452020872*(ta_a1-ta_a2))+(-0.00539375189112417))*(ta_a1-ta_a2))+(-0.23686638163961476))*(ta_a1-ta_a2))+0.3633333333333334),(((((((-0.014694654793320973)*(ta_a1-ta_a2))+0.07446189194261402)*(ta_a1-ta_a2))+(-0.14991240186123728))*(ta_a1-ta_a2))+0.15365369432280304)))))
}
#declare ta_c77 = function(ta_a1) {
  ta_c78(ta_a1,
  min(floor(ta_a1),8))
}
#declare ta_c76 = function(ta_a1) {
  ta_c77((9*min(max(ta_a1,0),1)))
}
#declare ta_g = function(x, y, z) {
  ta_c76(ta_value(x,y,z))
}
// colour channel
#declare ta_c81 = function(ta_a1, ta_a2) {
  select((ta_a2-4),select((ta_a2-2),select((ta_a2-1),(((((((-0.19928443019591624)*(ta_a1-ta_a2))+0.345054137380563)*(ta_a1-ta_a2))+0.14576970718464696)*(ta_a1-ta_a2))+0.29691358024691356),(((((((-0.09510825191567718)*(ta_a1-ta_a2))+0.04159352890440826)*(ta_a1-ta_a2))+0.23802469135802476)*(ta_a1-ta_a2))+0.5884529946162075)),select((ta_a2-3),((((((0.013210808285935599*(ta_a1-ta_a2))+(-0.16183378321288236))*(ta_a1-ta_a2))+0.03588699341980911)*(ta_a1-ta_a2))+0.7729629629629631),((((((0.23885899070225697*(ta_a1-ta_a2))+(-0.3742711573432678))*(ta_a1-ta_a2))+(-0.2481481481481482))*(ta_a1-ta_a2))+0.6602269814558257))),select((ta_a2-6),select((ta_a2-5),(((((((-0.0139147855723714)*(ta_a1-ta_a2))+0.11736160963361762)*(ta_a1-ta_a2))+(-0.28011349072791286))*(ta_a1-ta_a2))+0.27666666666666667),(((((((-0.12192944879995765)*(ta_a1-ta_a2))+0.21146148728883243)*(ta_a1-ta_a2))+(-0.0871346281777919))*(ta_a1-ta_a2))+0.1)),select((ta_a2-7),((((((0.10054806131820389*(ta_a1-ta_a2))+(-0.13294547162928674))*(ta_a1-ta_a2))+(-0.030000000000000006))*(ta_a1-ta_a2))+0.10239741031108288),select((ta_a2-8),(((((((-0.07937505078596888)*(ta_a1-ta_a2))+0.14752570179308988)*(ta_a1-ta_a2))+0.005753240696038116)*(ta_a1-ta_a2))+0.039999999999999994),(((((((-0.0145031462938838)*(ta_a1-ta_a2))+0.003278746515035902)*(ta_a1-ta_a2))+0.06267949192431124)*(ta_a1-ta_a2))+0.11390389170315911)))))
}
#declare ta_c80 = function(ta_a1) {
  ta_c81(ta_a1,
  min(floor(ta_a1),8))
}
#declare ta_c79 = function(ta_a1) {
  ta_c80((9*min(max(ta_a1,0),1)))
}
#declare ta_b = function(x, y, z) {
  ta_c79(ta_value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#declare ta_pigment = pigment {
  average
  pigment_map {
    [1 function { max(0, min(1, ta_r(x, y, z))) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, ta_g(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, ta_b(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
}
#declare ta_normal = normal { function { max(0, min(1, ta_value(x, y, z))) } }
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
    pigment { ta_pigment }
    finish { ambient 1 diffuse 0 }
  }
}
