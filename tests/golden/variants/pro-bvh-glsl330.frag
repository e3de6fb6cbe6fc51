#version 330

struct Hit
{
    float t;
    vec3 normal;
    int material;
    vec2 uv;
    vec3 tangent;
    float scale;
};

struct Ray
{
    vec3 origin;
    vec3 dir;
};

struct Material
{
    vec3 albedo;
    float kind;
    float specular;
    float shininess;
    int _texture;
    int normal_map;
};

struct BvhLeaf
{
    int kind;
    int count;
    int first;
    vec4 keys;
};

struct BvhClosest
{
    Hit hit;
    float key;
    int kind;
    int row;
};

const vec4 _730[108] = vec4[](vec4(-30.0, 22.0, -72.0, 5.0), vec4(-11.334, -4.075, -19.696, 0.425), vec4(-10.28, -3.975, -21.056, 0.525), vec4(-9.064, -4.125, -22.273, 0.375), vec4(-12.209, -3.925, -18.215, 0.575), vec4(-10.078, -4.0, -17.54, 0.5), vec4(-9.304, -4.15, -18.76, 0.35), vec4(-13.64, -3.975, -13.284, 0.525), vec4(-13.371, -4.125, -14.983, 0.375), vec4(-12.892, -4.025, -16.635, 0.475), vec4(-11.409, -4.05, -13.441, 0.45), vec4(-11.139, -3.95, -14.86, 0.55), vec4(-10.692, -4.1, -16.233, 0.4), vec4(-13.154, -4.025, -8.172, 0.475), vec4(-13.53, -3.925, -9.851, 0.575), vec4(-13.693, -4.075, -11.564, 0.425), vec4(-10.692, -3.95, -7.767, 0.55), vec4(-11.139, -4.1, -9.14, 0.4), vec4(-11.409, -4.0, -10.559, 0.5), vec4(-11.5, -4.15, -12.0, 0.35), vec4(-9.304, -4.15, -5.24, 0.35), vec4(-11.789, -3.975, -5.021, 0.525), vec4(-10.078, -4.05, -6.46, 0.45), vec4(-12.571, -4.125, -6.554, 0.375), vec4(-9.683, -3.925, -2.309, 0.575), vec4(-10.822, -4.075, -3.599, 0.425), vec4(-8.383, -4.05, -19.872, 0.45), vec4(-7.33, -3.95, -20.861, 0.55), vec4(-7.705, -4.025, -23.328, 0.475), vec4(-6.162, -4.1, -21.71, 0.4), vec4(-6.225, -3.925, -24.204, 0.575), vec4(-4.896, -4.0, -22.406, 0.5), vec4(-4.646, -4.075, -24.888, 0.425), vec4(-8.392, -4.025, -1.171, 0.475), vec4(-7.33, -4.1, -3.139, 0.4), vec4(-8.383, -4.0, -4.128, 0.5), vec4(-5.436, -3.975, 0.576, 0.525), vec4(-4.896, -4.05, -1.594, 0.45), vec4(-6.969, -4.125, -0.205, 0.375), vec4(-6.162, -3.95, -2.29, 0.55), vec4(-2.994, -3.975, -25.369, 0.525), vec4(-1.295, -4.125, -25.639, 0.375), vec4(0.425, -4.025, -25.693, 0.475), vec4(-3.554, -4.15, -22.937, 0.35), vec4(-2.155, -4.05, -23.296, 0.45), vec4(-0.722, -3.95, -23.477, 0.55), vec4(0.722, -4.1, -23.477, 0.4), vec4(2.138, -3.925, -25.532, 0.575), vec4(2.155, -4.0, -23.296, 0.5), vec4(3.817, -4.075, -25.158, 0.425), vec4(3.554, -4.15, -22.937, 0.35), vec4(5.436, -3.975, -24.576, 0.525), vec4(4.896, -4.05, -22.406, 0.45), vec4(-0.722, -4.1, -0.523, 0.4), vec4(-2.155, -4.0, -0.704, 0.5), vec4(-3.554, -4.15, -1.063, 0.35), vec4(-0.425, -4.025, 1.693, 0.475), vec4(-2.138, -3.925, 1.532, 0.575), vec4(-3.817, -4.075, 1.158, 0.425), vec4(2.994, -3.975, 1.369, 0.525), vec4(2.155, -4.05, -0.704, 0.45), vec4(1.295, -4.125, 1.639, 0.375), vec4(0.722, -3.95, -0.523, 0.55), vec4(4.896, -4.0, -1.594, 0.5), vec4(4.646, -4.075, 0.888, 0.425), vec4(3.554, -4.15, -1.063, 0.35), vec4(-4.5, -2.2, -14.0, 0.8), vec4(1.6, -2.4, -8.4, 0.6), vec4(-0.4, -2.5, -7.8, 0.5), vec4(-1.8, -2.6, -7.2, 0.4), vec4(3.2, -2.0, -10.8, 1.0), vec4(-2.8, -2.0, -10.0, 1.0), vec4(0.0, -1.4, -12.0, 1.5), vec4(6.969, -4.125, -23.795, 0.375), vec4(6.162, -3.95, -21.71, 0.55), vec4(7.33, -4.1, -20.861, 0.4), vec4(8.392, -4.025, -22.829, 0.475), vec4(9.683, -3.925, -21.691, 0.575), vec4(8.383, -4.0, -19.872, 0.5), vec4(9.304, -4.15, -18.76, 0.35), vec4(7.33, -3.95, -3.139, 0.55), vec4(7.705, -4.025, -0.672, 0.475), vec4(6.162, -4.1, -2.29, 0.4), vec4(6.225, -3.925, 0.204, 0.575), vec4(9.304, -4.15, -5.24, 0.35), vec4(8.383, -4.05, -4.128, 0.45), vec4(9.064, -4.125, -1.727, 0.375), vec4(10.822, -4.075, -20.401, 0.425), vec4(11.789, -3.975, -18.979, 0.525), vec4(10.078, -4.05, -17.54, 0.45), vec4(12.571, -4.125, -17.446, 0.375), vec4(10.692, -3.95, -16.233, 0.55), vec4(11.5, -4.15, -12.0, 0.35), vec4(11.139, -4.1, -14.86, 0.4), vec4(11.409, -4.0, -13.441, 0.5), vec4(13.154, -4.025, -15.828, 0.475), vec4(13.53, -3.925, -14.149, 0.575), vec4(13.693, -4.075, -12.436, 0.425), vec4(11.409, -4.05, -10.559, 0.45), vec4(11.139, -3.95, -9.14, 0.55), vec4(10.692, -4.1, -7.767, 0.4), vec4(13.64, -3.975, -10.716, 0.525), vec4(13.371, -4.125, -9.017, 0.375), vec4(12.892, -4.025, -7.365, 0.475), vec4(12.209, -3.925, -5.785, 0.575), vec4(10.078, -4.0, -6.46, 0.5), vec4(11.334, -4.075, -4.304, 0.425), vec4(10.28, -3.975, -2.944, 0.525));
const int _750[108] = int[](12, 10, 13, 6, 5, 7, 14, 10, 13, 6, 14, 0, 11, 13, 6, 5, 14, 0, 11, 7, 11, 5, 7, 10, 13, 6, 0, 11, 5, 7, 10, 14, 13, 10, 14, 0, 6, 11, 5, 7, 6, 5, 10, 0, 11, 7, 14, 13, 0, 6, 11, 5, 7, 7, 14, 0, 5, 10, 13, 13, 0, 6, 11, 7, 10, 14, 11, 7, 0, 13, 5, 4, 2, 10, 14, 0, 13, 6, 11, 7, 0, 6, 11, 5, 7, 14, 13, 5, 10, 14, 13, 0, 11, 11, 7, 6, 5, 10, 7, 14, 0, 5, 10, 13, 6, 11, 5, 10);
const vec4 _766[2] = vec4[](vec4(4.8, -1.5, -14.5, 0.8), vec4(0.0, -0.8, -12.0, 0.4));
const vec4 _779[2] = vec4[](vec4(0.0, 0.0, 0.0, 1.5707964), vec4(2.6, 0.0, 0.0, 0.31415927));
const vec4 _788[2] = vec4[](vec4(0.0, 0.6, 0.0, 0.0), vec4(0.0, 0.0, -2.6, 0.0));
const int _797[2] = int[](6, 8);
const vec4 _808[1] = vec4[](vec4(0.0, 1.0, 0.0, -4.5));
const vec4 _819[1] = vec4[](vec4(0.0, 0.0, 0.25, 3.0));
const vec4 _827[1] = vec4[](vec4(0.25, 0.0, 0.0, 0.0));
const int _836[1] = int[](1);
const vec4 _847[1] = vec4[](vec4(0.0, -3.0, -12.0, 9.0));
const vec3 _856[1] = vec3[](vec3(0.0, 1.0, 0.0));
const int _865[1] = int[](3);
const mat3 _908[14] = mat3[](mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 0.0), vec3(2.6, 0.0, 2.6)), mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 2.6), vec3(0.0, 0.0, 2.6)), mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(2.6, 2.6, 0.0)), mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 2.6, 0.0), vec3(2.6, 0.0, 0.0)), mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 0.0, 2.6), vec3(0.0, 2.6, 2.6)), mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 2.6, 0.0)), mat3(vec3(-7.8, -0.1, -14.3), vec3(0.0, 0.0, 2.6), vec3(2.6, 0.0, 2.6)), mat3(vec3(-7.8, -0.1, -14.3), vec3(2.6, 0.0, 2.6), vec3(2.6, 0.0, 0.0)), mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(0.0, 2.6, 2.6)), mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 0.0, 2.6)), mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 0.0, 0.0), vec3(2.6, 2.6, 0.0)), mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 2.6, 0.0), vec3(0.0, 2.6, 0.0)), mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 0.0, 0.0), vec3(9.0, 5.0, 0.0)), mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 5.0, 0.0), vec3(0.0, 5.0, 0.0)));
const int _917[14] = int[](4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 7, 7);
const vec3 _928[1] = vec3[](vec3(-6.5, -1.4, -13.0));
const mat3 _948[1] = mat3[](mat3(vec3(0.0, -0.19611613, 0.9805807), vec3(0.9593508, -0.2767358, -0.055347163), vec3(0.28221625, 0.94072086, 0.18814418)));
const vec2 _959[1] = vec2[](vec2(0.8, 0.28));
const int _968[1] = int[](9);
const mat3 _1635[89] = mat3[](mat3(vec3(-35.00132, -4.5004067, -77.00133), vec3(14.165275, 27.00132, 2.1680737), vec3(89.0, 0.0, 0.0)), mat3(vec3(-35.00132, 16.99868, -77.00133), vec3(-24.99868, 27.00132, -66.99867), vec3(0.0, 17.0, 0.0)), mat3(vec3(-14.165312, -4.5004067, -26.168407), vec3(14.165275, 2.000288, 2.1680737), vec3(89.0, 0.0, 0.0)), mat3(vec3(-14.165312, -4.5004015, -25.313402), vec3(-4.2205987, -0.099747054, 1.1011151), vec3(36.0, 0.0, 0.0)), mat3(vec3(-14.165312, -4.500382, -22.648384), vec3(-8.688618, -3.3496451, -1.7338223), vec3(19.0, 0.0, 0.0)), mat3(vec3(-14.165312, -4.500382, -22.648384), vec3(-8.688618, -3.3496451, -12.758689), vec3(12.0, 0.0, 0.0)), mat3(vec3(-12.784355, -4.500382, -22.648384), vec3(-8.688618, -3.3496451, -17.03967), vec3(9.0, 0.0, 0.0)), mat3(vec3(-11.759364, -4.500382, -22.648384), vec3(-8.688618, -3.449624, -19.270636), vec3(1.0, 75.0, 0.0)), mat3(vec3(-12.784355, -4.500355, -19.110336), vec3(-8.953664, -3.3496451, -17.03967), vec3(4.0, 139.0, 0.0)), mat3(vec3(-14.165312, -4.50034, -17.110342), vec3(-10.291685, -3.3996956, -12.758689), vec3(12.0, 0.0, 0.0)), mat3(vec3(-14.165312, -4.50034, -17.110342), vec3(-12.416659, -3.4496891, -12.758689), vec3(7.0, 203.0, 0.0)), mat3(vec3(-11.859289, -4.500314, -16.633316), vec3(-10.291685, -3.3996956, -12.990711), vec3(10.0, 267.0, 0.0)), mat3(vec3(-14.118293, -4.5002923, -12.350272), vec3(-8.9538145, -3.3497224, -1.7338223), vec3(19.0, 0.0, 0.0)), mat3(vec3(-14.118293, -4.5002923, -12.350272), vec3(-10.141774, -3.3497224, -7.2167745), vec3(16.0, 0.0, 0.0)), mat3(vec3(-14.118293, -4.5002923, -11.989293), vec3(-12.678742, -3.3497224, -7.696743), vec3(13.0, 331.0, 0.0)), mat3(vec3(-11.909259, -4.5002713, -12.350272), vec3(-10.141774, -3.3997746, -7.2167745), vec3(16.0, 396.0, 0.0)), mat3(vec3(-12.946237, -4.500236, -6.929236), vec3(-8.9538145, -3.3498223, -1.7338223), vec3(19.0, 0.0, 0.0)), mat3(vec3(-12.946237, -4.500236, -6.929236), vec3(-8.9538145, -3.4497817, -4.4957814), vec3(20.0, 460.0, 0.0)), mat3(vec3(-11.247197, -4.5001965, -4.024196), vec3(-9.107821, -3.3498223, -1.7338223), vec3(24.0, 522.0, 0.0)), mat3(vec3(-8.883169, -4.5004015, -25.313402), vec3(-4.2205987, -0.099747054, 1.1011151), vec3(36.0, 0.0, 0.0)), mat3(vec3(-8.883169, -4.5004015, -25.313402), vec3(-4.2205987, -3.3496008, 1.1011151), vec3(27.0, 0.0, 0.0)), mat3(vec3(-8.833347, -4.5004015, -25.313402), vec3(-4.2205987, -3.3496008, -19.421652), vec3(24.0, 0.0, 0.0)), mat3(vec3(-8.833347, -4.5003915, -23.803392), vec3(-6.7796435, -3.399644, -19.421652), vec3(26.0, 587.0, 0.0)), mat3(vec3(-6.8003993, -4.5004015, -25.313402), vec3(-4.2205987, -3.3496008, -21.309639), vec3(29.0, 652.0, 0.0)), mat3(vec3(-8.883169, -4.500169, -4.628169), vec3(-4.4458876, -3.399868, 1.1011151), vec3(27.0, 0.0, 0.0)), mat3(vec3(-8.883169, -4.500169, -4.628169), vec3(-6.9298515, -3.4998312, -0.6958451), vec3(33.0, 715.0, 0.0)), mat3(vec3(-7.3441334, -4.500133, -2.840132), vec3(-4.4458876, -3.399868, 1.1011151), vec3(36.0, 780.0, 0.0)), mat3(vec3(-7.8002534, -2.7002532, -14.300254), vec3(-5.1997466, -0.099747054, -11.699746), vec3(36.0, 0.0, 0.0)), mat3(vec3(-7.8002534, -2.7002532, -14.300254), vec3(-5.1997466, -0.099747054, -11.699746), vec3(35.0, 0.0, 0.0)), mat3(vec3(-7.8002534, -2.7002532, -14.300254), vec3(-5.1997466, -0.099747054, -11.699746), vec3(34.0, 0.0, 0.0)), mat3(vec3(-7.8002534, -2.7002532, -14.300254), vec3(-5.1997466, -0.099747054, -11.699746), vec3(33.0, 0.0, 0.0)), mat3(vec3(-7.8002534, -2.7002532, -14.300254), vec3(-5.1997466, -2.6997468, -11.699746), vec3(0.0, 882.0, 0.0)), mat3(vec3(-7.8002534, -2.7002532, -14.300254), vec3(-5.1997466, -0.099747054, -11.699746), vec3(2.0, 948.0, 0.0)), mat3(vec3(-7.80025, -0.10024956, -14.30025), vec3(-5.19975, -0.09975044, -11.69975), vec3(6.0, 1010.0, 0.0)), mat3(vec3(-5.2002373, -2.700237, -14.300238), vec3(-5.199763, -0.099763185, -11.699762), vec3(8.0, 1074.0, 0.0)), mat3(vec3(-7.80022, -2.7002196, -11.70022), vec3(-5.19978, -0.09978051, -11.6997795), vec3(10.0, 1138.0, 0.0)), mat3(vec3(-9.000354, -4.5004067, -26.168407), vec3(14.165275, 2.000288, 2.1680737), vec3(89.0, 0.0, 0.0)), mat3(vec3(-9.000354, -4.5004067, -26.168407), vec3(9.000354, 2.000288, 2.1680737), vec3(68.0, 0.0, 0.0)), mat3(vec3(-4.2420964, -4.5004067, -26.168407), vec3(5.9613976, -3.3495939, 2.1680737), vec3(53.0, 0.0, 0.0)), mat3(vec3(-3.904368, -4.5004067, -26.168407), vec3(5.9613976, -3.3495939, -21.955635), vec3(46.0, 0.0, 0.0)), mat3(vec3(-3.904368, -4.5004067, -26.168407), vec3(1.1223719, -3.3996253, -22.58663), vec3(43.0, 0.0, 0.0)), mat3(vec3(-3.5194058, -4.5004067, -26.168407), vec3(0.90040624, -3.4495943, -24.843592), vec3(40.0, 1163.0, 0.0)), mat3(vec3(-3.904368, -4.500375, -24.027376), vec3(1.1223719, -3.3996253, -22.58663), vec3(43.0, 1228.0, 0.0)), mat3(vec3(1.5625939, -4.5004063, -26.107409), vec3(5.9613976, -3.3495939, -21.955635), vec3(46.0, 0.0, 0.0)), mat3(vec3(1.5625939, -4.5004063, -26.107409), vec3(2.713406, -3.3495939, -22.795628), vec3(47.0, 1290.0, 0.0)), mat3(vec3(3.2036335, -4.500401, -25.583403), vec3(5.9613976, -3.4496026, -21.955635), vec3(49.0, 1356.0, 0.0)), mat3(vec3(-4.2420964, -4.5001025, -2.0941024), vec3(5.3961024, -3.3499172, 2.1680737), vec3(53.0, 0.0, 0.0)), mat3(vec3(-4.2420964, -4.5000963, -1.4130945), vec3(0.050073452, -3.3499172, 2.1680737), vec3(50.0, 0.0, 0.0)), mat3(vec3(-3.9040947, -4.500095, -1.4130945), vec3(-0.3219268, -3.499917, -0.12292684), vec3(53.0, 1419.0, 0.0)), mat3(vec3(-4.2420964, -4.5000963, 0.7329039), vec3(0.050073452, -3.3499172, 2.1680737), vec3(56.0, 1483.0, 0.0)), mat3(vec3(0.17192835, -4.5001025, -2.0941024), vec3(5.3961024, -3.399928, 2.0140738), vec3(53.0, 0.0, 0.0)), mat3(vec3(0.17192835, -4.500082, -1.1540766), vec3(3.5190818, -3.399928, 2.0140738), vec3(59.0, 1548.0, 0.0)), mat3(vec3(3.2039118, -4.5001025, -2.0941024), vec3(5.3961024, -3.4998975, 1.3130985), vec3(63.0, 1611.0, 0.0)), mat3(vec3(-9.000354, -3.0003529, -21.000355), vec3(9.000354, 2.000288, -2.9996471), vec3(68.0, 0.0, 0.0)), mat3(vec3(-9.000354, -3.0003529, -21.000355), vec3(9.000354, -2.9996471, -2.9996471), vec3(0.0, 1705.0, 0.0)), mat3(vec3(-5.300246, -3.000288, -18.00029), vec3(5.600247, 2.000288, -6.7998695), vec3(68.0, 0.0, 0.0)), mat3(vec3(-5.300246, -3.000288, -18.00029), vec3(5.600247, 2.000288, -13.199754), vec3(61.0, 0.0, 0.0)), mat3(vec3(-5.300246, -3.0002453, -15.300247), vec3(5.600247, -0.09975366, -13.199754), vec3(60.0, 0.0, 0.0)), mat3(vec3(-5.300246, -3.0002453, -14.800246), vec3(-3.6997545, -1.3997546, -13.199754), vec3(66.0, 1737.0, 0.0)), mat3(vec3(3.9997535, -2.9002466, -15.300247), vec3(5.600247, -0.09975366, -13.699753), vec3(0.0, 1817.0, 0.0)), mat3(vec3(-4.5002885, -3.000288, -18.00029), vec3(4.5002885, 2.000288, -17.99971), vec3(12.0, 1906.0, 0.0)), mat3(vec3(-3.8001847, -3.00019, -15.0002365), vec3(4.20019, 0.10021294, -6.7998695), vec3(68.0, 0.0, 0.0)), mat3(vec3(-2.2001305, -3.0001469, -9.000148), vec3(2.200147, -1.7998533, -6.7998695), vec3(67.0, 1931.0, 0.0)), mat3(vec3(-3.8001847, -3.00019, -15.0002365), vec3(4.20019, 0.10021294, -8.9997635), vec3(68.0, 0.0, 0.0)), mat3(vec3(-3.8001847, -3.00019, -11.800191), vec3(4.20019, -0.99981016, -8.999815), vec3(70.0, 1994.0, 0.0)), mat3(vec3(-3.0002353, -2.9002132, -15.0002365), vec3(3.0002353, 0.10021294, -8.9997635), vec3(68.0, 0.0, 0.0)), mat3(vec3(-1.500213, -2.9002132, -13.500214), vec3(1.500213, 0.10021294, -10.499786), vec3(72.0, 2057.0, 0.0)), mat3(vec3(-3.0002353, -1.2002352, -15.0002365), vec3(3.0002353, -0.39976484, -8.9997635), vec3(1.0, 2137.0, 0.0)), mat3(vec3(5.6116414, -4.50039, -24.170391), vec3(14.165275, -3.3496253, 0.77911735), vec3(89.0, 0.0, 0.0)), mat3(vec3(5.6116414, -4.50039, -24.170391), vec3(10.258375, -3.3496253, 0.77911735), vec3(76.0, 0.0, 0.0)), mat3(vec3(5.6116414, -4.50039, -24.170391), vec3(10.258375, -3.3496253, -18.409668), vec3(73.0, 0.0, 0.0)), mat3(vec3(5.6116414, -4.50039, -24.170391), vec3(7.7303495, -3.3996418, -20.46065), vec3(73.0, 2187.0, 0.0)), mat3(vec3(7.882658, -4.5003834, -23.304384), vec3(10.258375, -3.3496253, -18.409668), vec3(76.0, 2252.0, 0.0)), mat3(vec3(5.6498823, -4.5001764, -5.5901766), vec3(9.654177, -3.3498826, 0.77911735), vec3(76.0, 0.0, 0.0)), mat3(vec3(5.6498823, -4.5001383, -3.689138), vec3(8.180138, -3.3498826, 0.77911735), vec3(80.0, 2316.0, 0.0)), mat3(vec3(7.9328427, -4.5001764, -5.5901766), vec3(9.654177, -3.5998428, -1.3518425), vec3(84.0, 2379.0, 0.0)), mat3(vec3(9.577805, -4.5003633, -20.826365), vec3(14.165275, -3.3496916, -2.4188218), vec3(89.0, 0.0, 0.0)), mat3(vec3(9.627679, -4.5003633, -20.826365), vec3(14.118292, -3.3496916, -11.649735), vec3(84.0, 0.0, 0.0)), mat3(vec3(9.627679, -4.5003633, -20.826365), vec3(12.946339, -3.3996918, -15.682691), vec3(81.0, 0.0, 0.0)), mat3(vec3(10.396636, -4.5003633, -20.826365), vec3(12.314352, -3.4496484, -18.453646), vec3(87.0, 2442.0, 0.0)), mat3(vec3(9.627679, -4.500338, -17.990322), vec3(12.946339, -3.3996918, -15.682691), vec3(89.0, 2507.0, 0.0)), mat3(vec3(10.738705, -4.500324, -16.303326), vec3(14.118292, -3.3496916, -11.649735), vec3(84.0, 0.0, 0.0)), mat3(vec3(10.738705, -4.500294, -15.260295), vec3(11.909281, -3.49972, -11.649735), vec3(92.0, 2571.0, 0.0)), mat3(vec3(12.678676, -4.500324, -16.303326), vec3(14.118292, -3.3496916, -12.010708), vec3(95.0, 2635.0, 0.0)), mat3(vec3(9.577805, -4.5002737, -11.241274), vec3(14.165275, -3.349782, -2.4188218), vec3(89.0, 0.0, 0.0)), mat3(vec3(10.291786, -4.5002737, -11.241274), vec3(14.165275, -3.3997693, -6.889763), vec3(88.0, 0.0, 0.0)), mat3(vec3(10.291786, -4.5002484, -11.009249), vec3(11.859249, -3.3997693, -7.3667865), vec3(98.0, 2699.0, 0.0)), mat3(vec3(12.416762, -4.5002737, -11.241274), vec3(14.165275, -3.4497263, -6.889763), vec3(101.0, 2763.0, 0.0)), mat3(vec3(9.577805, -4.5002184, -6.9601946), vec3(12.784219, -3.349782, -2.4188218), vec3(104.0, 2828.0, 0.0)));
const vec4 _1758[45] = vec4[](vec4(107.0, 0.0, 0.0, 0.0), vec4(66.0, 68.0, 70.0, 0.0), vec4(64.0, 65.0, 67.0, 0.0), vec4(58.0, 60.0, 62.0, 0.0), vec4(59.0, 61.0, 63.0, 0.0), vec4(52.0, 54.0, 56.0, 0.0), vec4(51.0, 53.0, 55.0, 57.0), vec4(47.0, 48.0, 49.0, 50.0), vec4(44.0, 46.0, 0.0, 0.0), vec4(69.0, 71.0, 72.0, 0.0), vec4(73.0, 74.0, 75.0, 76.0), vec4(42.0, 43.0, 45.0, 0.0), vec4(38.0, 39.0, 40.0, 41.0), vec4(118.0, 119.0, 0.0, 0.0), vec4(114.0, 115.0, 122.0, 123.0), vec4(120.0, 121.0, 0.0, 0.0), vec4(124.0, 125.0, 0.0, 0.0), vec4(116.0, 117.0, 0.0, 0.0), vec4(78.0, 80.0, 82.0, 0.0), vec4(77.0, 79.0, 81.0, 83.0), vec4(84.0, 85.0, 0.0, 0.0), vec4(86.0, 87.0, 88.0, 89.0), vec4(33.0, 35.0, 37.0, 0.0), vec4(32.0, 34.0, 36.0, 0.0), vec4(28.0, 29.0, 30.0, 31.0), vec4(25.0, 26.0, 27.0, 0.0), vec4(111.0, 0.0, 0.0, 0.0), vec4(4.0, 0.0, 0.0, 0.0), vec4(109.0, 0.0, 0.0, 0.0), vec4(112.0, 113.0, 0.0, 0.0), vec4(3.0, 5.0, 6.0, 0.0), vec4(1.0, 2.0, 0.0, 0.0), vec4(0.0), vec4(108.0, 0.0, 0.0, 0.0), vec4(90.0, 91.0, 93.0, 0.0), vec4(92.0, 94.0, 95.0, 97.0), vec4(21.0, 22.0, 23.0, 24.0), vec4(17.0, 19.0, 20.0, 0.0), vec4(96.0, 98.0, 0.0, 0.0), vec4(99.0, 100.0, 101.0, 0.0), vec4(7.0, 103.0, 105.0, 0.0), vec4(102.0, 104.0, 106.0, 0.0), vec4(9.0, 11.0, 13.0, 0.0), vec4(8.0, 10.0, 12.0, 0.0), vec4(14.0, 15.0, 16.0, 18.0));
const vec4 _1795[15] = vec4[](vec4(0.15, 0.3, 0.85, 0.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.5, 0.55, 0.6, 0.0), vec4(0.96, 0.98, 1.0, 2.0), vec4(1.0, 1.0, 1.0, 3.0), vec4(0.15, 0.7, 0.2, 0.0), vec4(0.9, 0.9, 0.92, 1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.95, 0.45, 0.1, 0.0), vec4(0.55, 0.2, 0.75, 0.0), vec4(0.85, 0.15, 0.12, 0.0), vec4(1.0, 0.92, 0.65, 4.0), vec4(0.9, 0.9, 0.9, 0.0), vec4(0.9, 0.8, 0.2, 0.0));
const vec4 _1812[15] = vec4[](vec4(0.5, 30.0, 1.5, 0.0), vec4(0.1, 30.0, 1.5, 0.0), vec4(0.25, 40.0, 1.5, 0.0), vec4(0.1, 30.0, 1.5, 0.0), vec4(0.9, 80.0, 1.5, 0.0), vec4(0.8, 60.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.6, 30.0, 1.5, 0.0), vec4(0.05, 30.0, 1.5, 0.0), vec4(0.6, 50.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0));
const vec4 _1826[15] = vec4[](vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(0.143, 0.374, 1.442, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 3.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0));
const vec4 _1840[15] = vec4[](vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 2.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(3.983, 2.385, 1.603, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 4.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0));
const vec4 _1887[1] = vec4[](vec4(-30.0, 22.0, -72.0, 5.0));
const vec4 _1895[1] = vec4[](vec4(1.0, 0.65, 0.25, 14.0));

struct Pending
{
    Ray ray;
    vec3 coeff;
};

uniform sampler2D t_sky;
uniform sampler2D t_checker;
uniform sampler2D t_earth;
uniform sampler2D t_earth_normal;
uniform sampler2D t_moon;
uniform sampler2D t_moon_normal;
uniform int cfg_color_mode;
uniform vec3 u_eye;
uniform float u_time;
uniform int cfg_shadows;
uniform int cfg_glow;
uniform int cfg_normal_maps;
uniform int cfg_depth;

in vec3 v_ray;
layout(location = 0) out vec4 frag_color;

Ray sb_camera_ray(vec3 canvas_ray)
{
    return Ray(u_eye, normalize(canvas_ray));
}

Hit sb_no_hit()
{
    return Hit(1e+30, vec3(0.0, 1.0, 0.0), -1, vec2(0.0), vec3(1.0, 0.0, 0.0), 0.0);
}

vec3 sb_bvh_inverse(vec3 dir)
{
    vec3 s = vec3((dir.x < 0.0) ? (-1.0) : 1.0, (dir.y < 0.0) ? (-1.0) : 1.0, (dir.z < 0.0) ? (-1.0) : 1.0);
    return s / max(abs(dir), vec3(1e-30));
}

int sb_bvh_order(vec3 dir)
{
    return 0;
}

mat3 sb_bvh_node_at(int i)
{
    return _1635[i];
}

float sb_bvh_margin(float hit_t, float origin_scale)
{
    return 3.8146973e-06 * max(hit_t, origin_scale);
}

bool sb_bvh_box_hit(Ray ray, vec3 inv, mat3 node, float max_t)
{
    vec3 a = (node[0] - ray.origin) * inv;
    vec3 b = (node[1] - ray.origin) * inv;
    vec3 near = min(a, b);
    vec3 far = max(a, b);
    float t0 = max(max(near.x, near.y), near.z);
    float t1 = min(min(far.x, far.y), far.z);
    return ((t0 <= t1) && (t1 >= 0.0)) && (t0 <= max_t);
}

vec4 sb_bvh_keys_at(int i)
{
    return _1758[i];
}

BvhLeaf sb_bvh_leaf(mat3 node)
{
    int code = int(node[2].y);
    int leaf = code / 64;
    int rest = code - (64 * leaf);
    int kind = rest / 8;
    return BvhLeaf(kind, rest - (8 * kind), int(node[2].x), sb_bvh_keys_at(leaf));
}

vec4 sb_sphere_at(int i)
{
    return _730[i];
}

vec4 sb_moving_base_at(int i)
{
    return _766[i];
}

vec4 sb_moving_u_at(int i)
{
    return _779[i];
}

vec4 sb_moving_v_at(int i)
{
    return _788[i];
}

vec4 sb_sphere_row(vec3 centre, float radius)
{
    return vec4(centre, radius);
}

vec4 sb_moving_sphere(int i)
{
    vec4 base = sb_moving_base_at(i);
    vec4 u = sb_moving_u_at(i);
    vec4 v = sb_moving_v_at(i);
    float angle = (u.w * u_time) + v.w;
    return sb_sphere_row((base.xyz + (u.xyz * cos(angle))) + (v.xyz * sin(angle)), base.w);
}

vec4 sb_bvh_sphere(int kind, int row)
{
    vec4 s = vec4(0.0);
    if (kind <= 2)
    {
        s = sb_sphere_at(row);
    }
    if (kind >= 3)
    {
        s = sb_moving_sphere(row);
    }
    return s;
}

vec3 sb_ray_point(vec3 f, vec3 dir, float s)
{
    float as = abs(s);
    float _2466 = 0.0;
    if (as < 2048.0)
    {
        _2466 = 1.0;
    }
    else
    {
        float _2473 = 0.0;
        if (as < 32768.0)
        {
            _2473 = 16.0;
        }
        else
        {
            _2473 = (as < 524288.0) ? 256.0 : 4096.0;
        }
        _2466 = _2473;
    }
    float q = _2466;
    float s_hi = floor(s / q) * q;
    vec3 d_hi = floor(dir * 4096.0) * 0.00024414062;
    return (f + (d_hi * s_hi)) + (((dir - d_hi) * s_hi) + (dir * (s - s_hi)));
}

float sb_sphere_roots(vec3 f, vec3 perp, float b, float r2, float t_min)
{
    float disc = r2 - dot(perp, perp);
    float t = 1e+30;
    if (disc >= 0.0)
    {
        float c = dot(f, f) - r2;
        float q = b + (((b >= 0.0) ? 1.0 : (-1.0)) * sqrt(disc));
        float _2546 = 0.0;
        if (q != 0.0)
        {
            _2546 = c / q;
        }
        else
        {
            _2546 = 0.0;
        }
        float t0 = _2546;
        float t1 = q;
        float near_t = min(t0, t1);
        float far_t = max(t0, t1);
        float _2567 = 0.0;
        if (near_t > t_min)
        {
            _2567 = near_t;
        }
        else
        {
            _2567 = (far_t > t_min) ? far_t : 1e+30;
        }
        t = _2567;
    }
    return t;
}

float sb_hit_sphere(Ray ray, vec4 sphere, float t_min)
{
    vec3 f = ray.origin - sphere.xyz;
    float b = -dot(f, ray.dir);
    return sb_sphere_roots(f, sb_ray_point(f, ray.dir, b), b, sphere.w * sphere.w, t_min);
}

bool sb_bvh_closer(float t, float key, float hit_t, float hit_key, float origin_scale)
{
    float margin = sb_bvh_margin(hit_t, origin_scale);
    bool _3767 = t < (hit_t - margin);
    bool _3783 = false;
    if (!_3767)
    {
        _3783 = ((t <= (hit_t + margin)) && (t < 1e+30)) && (key < hit_key);
    }
    else
    {
        _3783 = _3767;
    }
    return _3783;
}

void sb_record(inout Hit hit, float t, vec3 normal, int material, vec2 uv, vec3 tangent)
{
    hit.t = t;
    hit.normal = normal;
    hit.material = material;
    hit.uv = uv;
    hit.tangent = tangent;
    hit.scale = 0.0;
}

void sb_record_sphere(inout Hit hit, Ray ray, float t, vec4 sphere, int material)
{
    sb_record(hit, t, ((ray.origin + (ray.dir * t)) - sphere.xyz) / vec3(sphere.w), material, vec2(-1.0), vec3(0.0));
    hit.scale = sphere.w;
}

void sb_bvh_take(inout BvhClosest c, float key, int kind, int row)
{
    c.key = key;
    c.kind = kind;
    c.row = row;
}

vec3 sb_disc_n_at(int i)
{
    return _856[i];
}

vec4 sb_disc_at(int i)
{
    return _847[i];
}

float sb_hit_plane(Ray ray, vec4 plane, float t_min)
{
    float denom = dot(plane.xyz, ray.dir);
    float t = 1e+30;
    if (abs(denom) > 1e-12)
    {
        float tp = (plane.w - dot(plane.xyz, ray.origin)) / denom;
        t = (tp > t_min) ? tp : 1e+30;
    }
    return t;
}

float sb_hit_disc(Ray ray, vec4 centre_radius, vec3 normal, float t_min)
{
    float t = sb_hit_plane(ray, vec4(normal, dot(normal, centre_radius.xyz)), t_min);
    if (t < 1e+30)
    {
        vec3 q = (ray.origin - centre_radius.xyz) + (ray.dir * t);
        t = (dot(q, q) <= (centre_radius.w * centre_radius.w)) ? t : 1e+30;
    }
    return t;
}

mat3 sb_tri_at(int i)
{
    return _908[i];
}

vec3 sb_permute(vec3 v, int kz)
{
    vec3 _2730 = vec3(0.0);
    if (kz == 0)
    {
        _2730 = v.yzx;
    }
    else
    {
        vec3 _2738 = vec3(0.0);
        if (kz == 1)
        {
            _2738 = v.zxy;
        }
        else
        {
            _2738 = v;
        }
        _2730 = _2738;
    }
    return _2730;
}

float sb_edge(vec2 p, vec2 q)
{
    bool _2754 = p.x > q.x;
    bool _2771 = false;
    if (!_2754)
    {
        bool _2762 = p.x == q.x;
        bool _2770 = false;
        if (_2762)
        {
            _2770 = p.y > q.y;
        }
        else
        {
            _2770 = _2762;
        }
        _2771 = _2770;
    }
    else
    {
        _2771 = _2754;
    }
    bool swap = _2771;
    vec2 lo = swap ? q : p;
    vec2 hi = swap ? p : q;
    float e = (lo.x * hi.y) - (lo.y * hi.x);
    float _2798 = 0.0;
    if (swap)
    {
        _2798 = -e;
    }
    else
    {
        _2798 = e;
    }
    return _2798;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min)
{
    vec3 ad = abs(ray.dir);
    int _2818 = 0;
    if (ad.x > ad.y)
    {
        _2818 = (ad.x > ad.z) ? 0 : 2;
    }
    else
    {
        _2818 = (ad.y > ad.z) ? 1 : 2;
    }
    int kz = _2818;
    vec3 d = sb_permute(ray.dir, kz);
    vec3 a = sb_permute(v0 - ray.origin, kz);
    vec3 b = a + sb_permute(e1, kz);
    vec3 c = a + sb_permute(e2, kz);
    if (d.z < 0.0)
    {
        d = d.yxz;
        a = a.yxz;
        b = b.yxz;
        c = c.yxz;
    }
    float sx = d.x / d.z;
    float sy = d.y / d.z;
    float sz = 1.0 / d.z;
    vec2 a2 = a.xy - (vec2(sx, sy) * a.z);
    vec2 b2 = b.xy - (vec2(sx, sy) * b.z);
    vec2 c2 = c.xy - (vec2(sx, sy) * c.z);
    float u = sb_edge(c2, b2);
    float v = sb_edge(a2, c2);
    float w = sb_edge(b2, a2);
    float t = 1e+30;
    bool _2953 = ((u < 0.0) || (v < 0.0)) || (w < 0.0);
    bool _2964 = false;
    if (_2953)
    {
        _2964 = ((u > 0.0) || (v > 0.0)) || (w > 0.0);
    }
    else
    {
        _2964 = _2953;
    }
    bool outside = _2964;
    float det = (u + v) + w;
    if ((!outside) && (det != 0.0))
    {
        float tt = ((((u * a.z) + (v * b.z)) + (w * c.z)) * sz) / det;
        t = (tt > t_min) ? tt : 1e+30;
    }
    return t;
}

void sb_bvh_test_leaf(Ray ray, BvhLeaf leaf, float origin_scale, inout BvhClosest c)
{
    for (int k = 0; k < 4; k++)
    {
        if (k < leaf.count)
        {
            int row = leaf.first + k;
            float key = leaf.keys[k];
            if (leaf.kind <= 4)
            {
                vec4 sphere = sb_bvh_sphere(leaf.kind, row);
                float t = sb_hit_sphere(ray, sphere, 0.0);
                if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale))
                {
                    Hit param_10 = c.hit;
                    sb_record_sphere(param_10, ray, t, sphere, 0);
                    c.hit = param_10;
                    sb_bvh_take(c, key, leaf.kind, row);
                }
            }
            if (leaf.kind == 5)
            {
                vec3 n = sb_disc_n_at(row);
                float t_1 = sb_hit_disc(ray, sb_disc_at(row), n, 0.0);
                if (sb_bvh_closer(t_1, key, c.hit.t, c.key, origin_scale))
                {
                    Hit param_30 = c.hit;
                    sb_record(param_30, t_1, n, 0, vec2(0.0), vec3(1.0, 0.0, 0.0));
                    c.hit = param_30;
                    sb_bvh_take(c, key, leaf.kind, row);
                }
            }
            if (leaf.kind == 6)
            {
                mat3 tri = sb_tri_at(row);
                float t_2 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0);
                if (sb_bvh_closer(t_2, key, c.hit.t, c.key, origin_scale))
                {
                    Hit param_51 = c.hit;
                    sb_record(param_51, t_2, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
                    c.hit = param_51;
                    sb_bvh_take(c, key, leaf.kind, row);
                }
            }
        }
    }
}

int sb_bvh_next(int node, mat3 n, bool hit)
{
    bool _3738 = false;
    if (!hit)
    {
        _3738 = n[2].y != 0.0;
    }
    else
    {
        _3738 = hit;
    }
    int _3739 = 0;
    if (_3738)
    {
        _3739 = node + 1;
    }
    else
    {
        _3739 = int(n[2].x);
    }
    return _3739;
}

vec4 sb_plane_at(int i)
{
    return _808[i];
}

vec4 sb_plane_u_at(int i)
{
    return _819[i];
}

vec4 sb_plane_v_at(int i)
{
    return _827[i];
}

int sb_plane_mat_at(int i)
{
    return _836[i];
}

vec3 sb_torus_centre_at(int i)
{
    return _928[i];
}

mat3 sb_torus_frame_at(int i)
{
    return _948[i];
}

vec2 sb_torus_radii_at(int i)
{
    return _959[i];
}

vec4 sb_torus_roots(vec3 ro, vec3 rd, float big_r, float small_r)
{
    float po = 1.0;
    float big_r2 = big_r * big_r;
    float small_r2 = small_r * small_r;
    float m = dot(ro, ro);
    float n = dot(ro, rd);
    float k = ((m - small_r2) - big_r2) * 0.5;
    float k3 = n;
    float k2 = ((n * n) + ((big_r2 * rd.z) * rd.z)) + k;
    float k1 = (k * n) + ((big_r2 * ro.z) * rd.z);
    float k0 = ((k * k) + ((big_r2 * ro.z) * ro.z)) - (big_r2 * small_r2);
    if (abs((k3 * ((k3 * k3) - k2)) + k1) < 0.01)
    {
        po = -1.0;
        float tmp = k1;
        k1 = k3;
        k3 = tmp;
        k0 = 1.0 / k0;
        k1 *= k0;
        k2 *= k0;
        k3 *= k0;
    }
    float c2 = ((2.0 * k2) - ((3.0 * k3) * k3)) / 3.0;
    float c1 = 2.0 * ((k3 * ((k3 * k3) - k2)) + k1);
    float c0 = ((k3 * ((k3 * ((((-3.0) * k3) * k3) + (4.0 * k2))) - (8.0 * k1))) + (4.0 * k0)) / 3.0;
    float qq = (c2 * c2) + c0;
    float rr = (((3.0 * c0) * c2) - ((c2 * c2) * c2)) - (c1 * c1);
    float h = (rr * rr) - ((qq * qq) * qq);
    float z = 0.0;
    if (h < 0.0)
    {
        float sq = sqrt(qq);
        z = (2.0 * sq) * cos(acos(clamp(rr / (sq * qq), -1.0, 1.0)) / 3.0);
    }
    else
    {
        float sq_1 = pow(sqrt(h) + abs(rr), 0.33333334);
        z = ((rr >= 0.0) ? 1.0 : (-1.0)) * abs(sq_1 + (qq / sq_1));
    }
    z = c2 - z;
    float d1 = z - (3.0 * c2);
    float d2 = (z * z) - (3.0 * c0);
    vec4 roots = vec4(1e+30);
    bool valid = true;
    if (abs(d1) < 0.0001)
    {
        valid = d2 >= 0.0;
        d2 = sqrt(max(d2, 0.0));
    }
    else
    {
        valid = d1 >= 0.0;
        d1 = sqrt(max(d1, 0.0) * 0.5);
        float _2288 = 0.0;
        if (d1 != 0.0)
        {
            _2288 = c1 / d1;
        }
        else
        {
            _2288 = 0.0;
        }
        d2 = _2288;
    }
    if (valid)
    {
        float h1 = ((d1 * d1) - z) + d2;
        if (h1 > 0.0)
        {
            h1 = sqrt(h1);
            vec2 _2325 = vec2(((-d1) - h1) - k3, ((-d1) + h1) - k3);
            roots.x = _2325.x;
            roots.y = _2325.y;
        }
        float h2 = ((d1 * d1) - z) - d2;
        if (h2 > 0.0)
        {
            h2 = sqrt(h2);
            vec2 _2354 = vec2((d1 - h2) - k3, (d1 + h2) - k3);
            roots.z = _2354.x;
            roots.w = _2354.y;
        }
        if (po < 0.0)
        {
            float _2367 = 0.0;
            if (roots.x < 1e+30)
            {
                _2367 = 2.0 / roots.x;
            }
            else
            {
                _2367 = 1e+30;
            }
            float _2378 = 0.0;
            if (roots.y < 1e+30)
            {
                _2378 = 2.0 / roots.y;
            }
            else
            {
                _2378 = 1e+30;
            }
            float _2389 = 0.0;
            if (roots.z < 1e+30)
            {
                _2389 = 2.0 / roots.z;
            }
            else
            {
                _2389 = 1e+30;
            }
            float _2400 = 0.0;
            if (roots.w < 1e+30)
            {
                _2400 = 2.0 / roots.w;
            }
            else
            {
                _2400 = 1e+30;
            }
            roots = vec4(_2367, _2378, _2389, _2400);
        }
    }
    return roots;
}

float sb_torus_newton(vec3 ro, vec3 rd, float big_r, float small_r, float t)
{
    vec3 p = ro + (rd * t);
    float big_r2 = big_r * big_r;
    float k = (dot(p, p) + big_r2) - (small_r * small_r);
    float f = (k * k) - ((4.0 * big_r2) * dot(p.xy, p.xy));
    float df = ((4.0 * k) * dot(p, rd)) - ((8.0 * big_r2) * dot(p.xy, rd.xy));
    float _3057 = 0.0;
    if (df != 0.0)
    {
        _3057 = f / df;
    }
    else
    {
        _3057 = 0.0;
    }
    float dt = _3057;
    float _3070 = 0.0;
    if (abs(dt) < (0.1 * small_r))
    {
        _3070 = t - dt;
    }
    else
    {
        _3070 = t;
    }
    return _3070;
}

float sb_torus_take(float best, vec3 ro, vec3 rd, float big_r, float small_r, float t, float t_min)
{
    float tr = t;
    if (t < 1e+30)
    {
        tr = sb_torus_newton(ro, rd, big_r, small_r, t);
        tr = sb_torus_newton(ro, rd, big_r, small_r, tr);
    }
    float _3112 = 0.0;
    if (tr > t_min)
    {
        _3112 = min(best, tr);
    }
    else
    {
        _3112 = best;
    }
    return _3112;
}

float sb_hit_torus(Ray ray, vec3 centre, mat3 frame, float big_r, float small_r, float t_min)
{
    vec3 f = ray.origin - centre;
    float bound = big_r + (2.0 * small_r);
    float b = dot(f, ray.dir);
    vec3 perp = f - (ray.dir * b);
    float disc = (bound * bound) - dot(perp, perp);
    float t = 1e+30;
    if (disc > 0.0)
    {
        float sq = sqrt(disc);
        float shift = (-b) - sq;
        float inv_r = 1.0 / big_r;
        float s = small_r * inv_r;
        vec3 ro = (sb_ray_point(f, ray.dir, shift) * frame) * inv_r;
        vec3 rd = ray.dir * frame;
        vec4 roots = sb_torus_roots(ro, rd, 1.0, s);
        float tl_min = (t_min - shift) * inv_r;
        float tl = sb_torus_take(1e+30, ro, rd, 1.0, s, roots.x, tl_min);
        tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.y, tl_min);
        tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.z, tl_min);
        tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.w, tl_min);
        float _3268 = 0.0;
        if (tl < 1e+30)
        {
            _3268 = (tl * big_r) + shift;
        }
        else
        {
            _3268 = 1e+30;
        }
        t = _3268;
    }
    return t;
}

vec3 sb_torus_normal(vec3 p_world, vec3 centre, mat3 frame, float big_r, float small_r)
{
    float inv_r = 1.0 / big_r;
    vec3 p = ((p_world - centre) * frame) * inv_r;
    float s = small_r * inv_r;
    vec3 n = p * (vec3(dot(p, p) - (s * s)) - vec3(1.0, 1.0, -1.0));
    return normalize(frame * n);
}

int sb_torus_mat_at(int i)
{
    return _968[i];
}

float sb_torus_scale(vec2 radii)
{
    return min(32.0 * (radii.x + radii.y), 1024.0 * radii.y);
}

int sb_sphere_mat_at(int i)
{
    return _750[i];
}

int sb_moving_mat_at(int i)
{
    return _797[i];
}

int sb_disc_mat_at(int i)
{
    return _865[i];
}

int sb_tri_mat_at(int i)
{
    return _917[i];
}

int sb_bvh_material(int kind, int row)
{
    int m = 0;
    if ((kind == 1) || (kind == 2))
    {
        m = sb_sphere_mat_at(row);
    }
    if ((kind == 3) || (kind == 4))
    {
        m = sb_moving_mat_at(row);
    }
    if (kind == 5)
    {
        m = sb_disc_mat_at(row);
    }
    if (kind == 6)
    {
        m = sb_tri_mat_at(row);
    }
    return m;
}

vec2 sb_direction_uv(vec3 d)
{
    return vec2(0.5 + (atan(d.z, d.x) / 6.2831855), acos(clamp(d.y, -1.0, 1.0)) / 3.1415927);
}

vec3 sb_sphere_tangent(vec3 n)
{
    vec3 t = vec3(-n.z, 0.0, n.x);
    float len2 = dot(t, t);
    vec3 _3474 = vec3(0.0);
    if (len2 > 1e-12)
    {
        _3474 = t * inversesqrt(len2);
    }
    else
    {
        _3474 = vec3(1.0, 0.0, 0.0);
    }
    return _3474;
}

void sb_finish_hit(inout Hit hit)
{
    if (all(equal(hit.tangent, vec3(0.0))))
    {
        hit.uv = sb_direction_uv(hit.normal);
        hit.tangent = sb_sphere_tangent(hit.normal);
    }
}

Hit sb_find_closest(Ray ray)
{
    BvhClosest c = BvhClosest(sb_no_hit(), 0.0, 0, 0);
    vec3 inv = sb_bvh_inverse(ray.dir);
    vec3 ao = abs(ray.origin);
    float origin_scale = max(ao.x, max(ao.y, ao.z));
    int base = sb_bvh_order(ray.dir);
    int node = 0;
    for (int _step = 0; _step < 89; _step++)
    {
        if (node >= 89)
        {
            break;
        }
        mat3 n = sb_bvh_node_at(base + node);
        bool hit = sb_bvh_box_hit(ray, inv, n, c.hit.t + sb_bvh_margin(c.hit.t, origin_scale));
        bool _4131 = false;
        if (hit)
        {
            _4131 = n[2].y != 0.0;
        }
        else
        {
            _4131 = hit;
        }
        if (_4131)
        {
            sb_bvh_test_leaf(ray, sb_bvh_leaf(n), origin_scale, c);
        }
        node = sb_bvh_next(node, n, hit);
    }
    for (int i = 0; i < 1; i++)
    {
        vec4 plane = sb_plane_at(i);
        float t = sb_hit_plane(ray, plane, 0.0);
        float key = float(110 + i);
        if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale))
        {
            vec3 p = ray.origin + (ray.dir * t);
            vec4 pu = sb_plane_u_at(i);
            vec4 pv = sb_plane_v_at(i);
            vec2 uv = vec2(dot(p, pu.xyz) + pu.w, dot(p, pv.xyz) + pv.w);
            int param_28 = i;
            Hit param_29 = c.hit;
            float param_30 = t;
            vec3 param_31 = plane.xyz;
            int param_32 = sb_plane_mat_at(param_28);
            vec2 param_33 = uv;
            vec3 param_34 = normalize(pu.xyz);
            sb_record(param_29, param_30, param_31, param_32, param_33, param_34);
            c.hit = param_29;
            sb_bvh_take(c, key, 0, 0);
        }
    }
    for (int i_1 = 0; i_1 < 1; i_1++)
    {
        vec3 centre = sb_torus_centre_at(i_1);
        mat3 frame = sb_torus_frame_at(i_1);
        vec2 radii = sb_torus_radii_at(i_1);
        float t_1 = sb_hit_torus(ray, centre, frame, radii.x, radii.y, 0.0);
        float key_1 = float(126 + i_1);
        if (sb_bvh_closer(t_1, key_1, c.hit.t, c.key, origin_scale))
        {
            vec3 n_1 = sb_torus_normal(ray.origin + (ray.dir * t_1), centre, frame, radii.x, radii.y);
            int param_58 = i_1;
            Hit param_59 = c.hit;
            float param_60 = t_1;
            vec3 param_61 = n_1;
            int param_62 = sb_torus_mat_at(param_58);
            vec2 param_63 = vec2(0.0);
            vec3 param_64 = vec3(1.0, 0.0, 0.0);
            sb_record(param_59, param_60, param_61, param_62, param_63, param_64);
            c.hit = param_59;
            c.hit.scale = sb_torus_scale(radii);
            sb_bvh_take(c, key_1, 0, 0);
        }
    }
    if (c.kind > 0)
    {
        c.hit.material = sb_bvh_material(c.kind, c.row);
    }
    Hit param_72 = c.hit;
    sb_finish_hit(param_72);
    c.hit = param_72;
    return c.hit;
}

bool sb_on(int live)
{
    return live != 0;
}

vec4 sb_glow_sphere_at(int i)
{
    return _1887[i];
}

vec4 sb_glow_color_at(int i)
{
    return _1895[i];
}

vec3 sb_glow(Ray ray, float hit_t)
{
    vec3 glow = vec3(0.0);
    for (int i = 0; i < 1; i++)
    {
        vec4 sphere = sb_glow_sphere_at(i);
        vec4 color = sb_glow_color_at(i);
        vec3 to_centre = sphere.xyz - ray.origin;
        float t_close = dot(to_centre, ray.dir);
        bool _4778 = t_close > 0.0;
        bool _4787 = false;
        if (_4778)
        {
            _4787 = t_close < (hit_t + sphere.w);
        }
        else
        {
            _4787 = _4778;
        }
        if (_4787)
        {
            vec3 perp = to_centre - (ray.dir * t_close);
            float d = max(length(perp) - sphere.w, 0.0);
            float x = clamp(1.0 - (d / color.w), 0.0, 1.0);
            glow += (color.xyz * ((x * x) * x));
        }
    }
    return glow;
}

vec3 sb_sample_sky(vec2 uv)
{
    return texture(t_sky, uv).xyz;
}

vec3 sb_background(vec3 dir)
{
    return sb_sample_sky(sb_direction_uv(dir));
}

bool sb_material_known(int id)
{
    return (id >= 0) && (id < 15);
}

vec4 sb_mat_albedo_at(int i)
{
    return _1795[i];
}

vec4 sb_mat_spec_at(int i)
{
    return _1812[i];
}

vec4 sb_mat_n_at(int i)
{
    return _1826[i];
}

vec4 sb_mat_k_at(int i)
{
    return _1840[i];
}

Material sb_material(int id)
{
    Material m = Material(vec3(0.0), 0.0, 0.0, 1.0, -1, -1);
    if (sb_material_known(id))
    {
        vec4 albedo = sb_mat_albedo_at(id);
        vec4 spec = sb_mat_spec_at(id);
        int param_3 = id;
        int param_4 = id;
        m = Material(albedo.xyz, albedo.w, spec.x, spec.y, int(sb_mat_n_at(param_3).w), int(sb_mat_k_at(param_4).w));
    }
    return m;
}

vec3 sb_sample_texture(int slot, vec2 uv)
{
    vec3 c = vec3(1.0);
    if (slot == 0)
    {
        c = texture(t_checker, uv).xyz;
    }
    if (slot == 1)
    {
        c = texture(t_earth, uv).xyz;
    }
    if (slot == 2)
    {
        c = texture(t_earth_normal, uv).xyz;
    }
    if (slot == 3)
    {
        c = texture(t_moon, uv).xyz;
    }
    if (slot == 4)
    {
        c = texture(t_moon_normal, uv).xyz;
    }
    return c;
}

vec3 sb_apply_normal_map(vec3 n, vec3 tangent, vec3 encoded)
{
    vec3 m = normalize((encoded * 2.0) - vec3(1.0));
    vec3 t = normalize(tangent - (n * dot(n, tangent)));
    vec3 b = cross(t, n);
    return normalize(((t * m.x) + (b * m.y)) + (n * m.z));
}

float sb_offset_length(vec3 p, vec3 from, float scale)
{
    vec3 m = max(abs(p), abs(from));
    return max(1e-30, 3.8146973e-06 * max(max(m.x, max(m.y, m.z)), scale));
}

vec3 sb_light_pos(int i)
{
    vec3 v = vec3(0.0);
    if (i == 0)
    {
        v = vec3(10.0, 12.0, -2.0);
    }
    if (i == 1)
    {
        v = vec3(-10.0, 9.0, -6.0);
    }
    if (i == 2)
    {
        v = vec3(-30.0, 22.0, -72.0);
    }
    return v;
}

float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min)
{
    vec3 f = ray.origin - sphere.xyz;
    float b = -dot(f, ray.dir);
    return sb_sphere_roots(f, f + (ray.dir * b), b, sphere.w * sphere.w, t_min);
}

bool sb_bvh_leaf_blocks(Ray ray, BvhLeaf leaf, float max_t)
{
    bool blocked = false;
    for (int k = 0; k < 4; k++)
    {
        if (k < leaf.count)
        {
            int row = leaf.first + k;
            if (leaf.kind == 1)
            {
                bool _4425 = false;
                if (!blocked)
                {
                    int param = row;
                    Ray param_1 = ray;
                    vec4 param_2 = sb_sphere_at(param);
                    float param_3 = 0.0;
                    _4425 = sb_hit_sphere_shadow(param_1, param_2, param_3) < max_t;
                }
                else
                {
                    _4425 = blocked;
                }
                blocked = _4425;
            }
            if (leaf.kind == 3)
            {
                bool _4445 = false;
                if (!blocked)
                {
                    int param_4 = row;
                    Ray param_5 = ray;
                    vec4 param_6 = sb_moving_sphere(param_4);
                    float param_7 = 0.0;
                    _4445 = sb_hit_sphere_shadow(param_5, param_6, param_7) < max_t;
                }
                else
                {
                    _4445 = blocked;
                }
                blocked = _4445;
            }
            if (leaf.kind == 5)
            {
                bool _4469 = false;
                if (!blocked)
                {
                    int param_8 = row;
                    int param_9 = row;
                    Ray param_10 = ray;
                    vec4 param_11 = sb_disc_at(param_8);
                    vec3 param_12 = sb_disc_n_at(param_9);
                    float param_13 = 0.0;
                    _4469 = sb_hit_disc(param_10, param_11, param_12, param_13) < max_t;
                }
                else
                {
                    _4469 = blocked;
                }
                blocked = _4469;
            }
            if (leaf.kind == 6)
            {
                mat3 tri = sb_tri_at(row);
                bool _4498 = false;
                if (!blocked)
                {
                    _4498 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
                }
                else
                {
                    _4498 = blocked;
                }
                blocked = _4498;
            }
        }
    }
    return blocked;
}

bool sb_occluded(Ray ray, float max_t)
{
    bool blocked = false;
    for (int i = 0; i < 1; i++)
    {
        bool _4527 = false;
        if (!blocked)
        {
            int param = i;
            Ray param_1 = ray;
            vec4 param_2 = sb_plane_at(param);
            float param_3 = 0.0;
            _4527 = sb_hit_plane(param_1, param_2, param_3) < max_t;
        }
        else
        {
            _4527 = blocked;
        }
        blocked = _4527;
    }
    for (int i_1 = 0; i_1 < 1; i_1++)
    {
        vec2 radii = sb_torus_radii_at(i_1);
        bool _4566 = false;
        if (!blocked)
        {
            int param_5 = i_1;
            int param_6 = i_1;
            Ray param_7 = ray;
            vec3 param_8 = sb_torus_centre_at(param_5);
            mat3 param_9 = sb_torus_frame_at(param_6);
            float param_10 = radii.x;
            float param_11 = radii.y;
            float param_12 = 0.0;
            _4566 = sb_hit_torus(param_7, param_8, param_9, param_10, param_11, param_12) < max_t;
        }
        else
        {
            _4566 = blocked;
        }
        blocked = _4566;
    }
    vec3 inv = sb_bvh_inverse(ray.dir);
    int base = sb_bvh_order(ray.dir);
    int node = 0;
    for (int _step = 0; _step < 89; _step++)
    {
        if (blocked || (node >= 89))
        {
            break;
        }
        mat3 n = sb_bvh_node_at(base + node);
        bool hit = sb_bvh_box_hit(ray, inv, n, max_t);
        bool _4617 = false;
        if (hit)
        {
            _4617 = n[2].y != 0.0;
        }
        else
        {
            _4617 = hit;
        }
        if (_4617)
        {
            blocked = sb_bvh_leaf_blocks(ray, sb_bvh_leaf(n), max_t);
        }
        node = sb_bvh_next(node, n, hit);
    }
    return blocked;
}

vec3 sb_light_color(int i)
{
    vec3 v = vec3(0.0);
    if (i == 0)
    {
        v = vec3(0.75);
    }
    if (i == 1)
    {
        v = vec3(0.35, 0.3, 0.25);
    }
    if (i == 2)
    {
        v = vec3(0.45, 0.4, 0.3);
    }
    return v;
}

vec3 sb_shade(vec3 dir, vec3 p, vec3 n, vec3 above, Material m, vec3 albedo)
{
    if (m.kind == 4.0)
    {
        return albedo;
    }
    bvec3 _4660 = bvec3(m.kind == 0.0);
    vec3 diffuse_weight = vec3(_4660.x ? albedo.x : vec3(0.0).x, _4660.y ? albedo.y : vec3(0.0).y, _4660.z ? albedo.z : vec3(0.0).z);
    vec3 color = vec3(0.12, 0.12, 0.14) * diffuse_weight;
    for (int i = 0; i < 3; i++)
    {
        vec3 to_light = sb_light_pos(i) - p;
        float dist = length(to_light);
        vec3 l = to_light / vec3(dist);
        float ndl = dot(n, l);
        if (ndl > 0.0)
        {
            float visible = 1.0;
            bool _4701 = sb_on(cfg_shadows);
            bool _4711 = false;
            if (_4701)
            {
                _4711 = sb_occluded(Ray(above, l), dist);
            }
            else
            {
                _4711 = _4701;
            }
            if (_4711)
            {
                visible = 0.0;
            }
            vec3 h = normalize(l - dir);
            float spec = m.specular * pow(max(dot(n, h), 0.0), m.shininess);
            color += ((sb_light_color(i) * visible) * ((diffuse_weight * ndl) + vec3(spec)));
        }
    }
    return color;
}

float sb_ior(int id)
{
    int param = id;
    float _3329 = 0.0;
    if (sb_material_known(param))
    {
        _3329 = sb_mat_spec_at(id).z;
    }
    else
    {
        _3329 = 1.0;
    }
    return _3329;
}

vec3 sb_fresnel_schlick(float cos_theta, vec3 f0)
{
    float m = clamp(1.0 - cos_theta, 0.0, 1.0);
    float m2 = m * m;
    return f0 + ((vec3(1.0) - f0) * ((m2 * m2) * m));
}

int sb_level_bit(int level)
{
    int bit = 1;
    for (int k = 1; k < 6; k++)
    {
        if (k <= level)
        {
            bit *= 2;
        }
    }
    return bit;
}

vec3 sb_metal_n(int id)
{
    int param = id;
    vec3 _3343 = vec3(0.0);
    if (sb_material_known(param))
    {
        _3343 = sb_mat_n_at(id).xyz;
    }
    else
    {
        _3343 = vec3(1.0);
    }
    return _3343;
}

vec3 sb_metal_k(int id)
{
    int param = id;
    vec3 _3357 = vec3(0.0);
    if (sb_material_known(param))
    {
        _3357 = sb_mat_k_at(id).xyz;
    }
    else
    {
        _3357 = vec3(0.0);
    }
    return _3357;
}

vec3 sb_fresnel_conductor(float cos_theta, vec3 n, vec3 k)
{
    float c = clamp(cos_theta, 0.0, 1.0);
    float c2 = c * c;
    vec3 nk2 = (n * n) + (k * k);
    vec3 two_nc = (n * 2.0) * c;
    vec3 rs = ((nk2 - two_nc) + vec3(c2)) / ((nk2 + two_nc) + vec3(c2));
    vec3 rp = (((nk2 * c2) - two_nc) + vec3(1.0)) / (((nk2 * c2) + two_nc) + vec3(1.0));
    return (rs + rp) * 0.5;
}

vec3 sb_trace(Ray primary)
{
    vec3 color = vec3(0.0);
    Ray ray = primary;
    vec3 coeff = vec3(1.0);
    int level = 1;
    Pending stack[4] = Pending[](Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)));
    for (int i = 0; i < 4; i++)
    {
        stack[i] = Pending(Ray(vec3(0.0), vec3(0.0, 0.0, 1.0)), vec3(0.0));
    }
    int stack_size = 0;
    int pending_levels = 0;
    vec3 _4942 = vec3(0.0);
    float _5071 = 0.0;
    float _5099 = 0.0;
    for (int _step = 0; _step < 31; _step++)
    {
        bool alive = false;
        Hit hit = sb_find_closest(ray);
        if (sb_on(cfg_glow))
        {
            color += (coeff * sb_glow(ray, hit.t));
        }
        if (hit.material < 0)
        {
            color += (coeff * sb_background(ray.dir));
        }
        else
        {
            Material m = sb_material(hit.material);
            vec3 p = ray.origin + (ray.dir * hit.t);
            bool entering = dot(ray.dir, hit.normal) < 0.0;
            if (entering)
            {
                _4942 = hit.normal;
            }
            else
            {
                _4942 = -hit.normal;
            }
            vec3 n = _4942;
            vec3 albedo = m.albedo;
            if (m._texture >= 0)
            {
                albedo *= sb_sample_texture(m._texture, hit.uv);
            }
            bool _4972 = sb_on(cfg_normal_maps);
            bool _4978 = false;
            if (_4972)
            {
                _4978 = m.normal_map >= 0;
            }
            else
            {
                _4978 = _4972;
            }
            if (_4978)
            {
                n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
            }
            float lift = sb_offset_length(p, ray.origin, hit.scale);
            color += (coeff * sb_shade(ray.dir, p, n, p + (n * lift), m, albedo));
            float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
            bool _5037 = level < cfg_depth;
            bool _5043 = false;
            if (_5037)
            {
                _5043 = m.kind != 0.0;
            }
            else
            {
                _5043 = _5037;
            }
            bool _5049 = false;
            if (_5043)
            {
                _5049 = m.kind != 4.0;
            }
            else
            {
                _5049 = _5043;
            }
            if (_5049)
            {
                alive = true;
                level++;
                vec3 reflected = reflect(ray.dir, n);
                if (m.kind == 2.0)
                {
                    float ior = sb_ior(hit.material);
                    if (entering)
                    {
                        _5071 = 1.0 / ior;
                    }
                    else
                    {
                        _5071 = ior;
                    }
                    float eta = _5071;
                    vec3 refracted = refract(ray.dir, n, eta);
                    if (dot(refracted, refracted) > 0.0)
                    {
                        float f0 = (ior - 1.0) / (ior + 1.0);
                        if (entering)
                        {
                            _5099 = cos_i;
                        }
                        else
                        {
                            _5099 = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
                        }
                        vec3 fresnel = sb_fresnel_schlick(_5099, vec3(f0 * f0));
                        Pending next = Pending(Ray(p + ((-n) * lift), normalize(refracted)), (coeff * (vec3(1.0) - fresnel)) * albedo);
                        for (int i_1 = 0; i_1 < 4; i_1++)
                        {
                            if (i_1 == stack_size)
                            {
                                stack[i_1] = next;
                            }
                        }
                        stack_size++;
                        pending_levels += sb_level_bit(level);
                        coeff *= fresnel;
                    }
                }
                if (m.kind == 1.0)
                {
                    coeff *= sb_fresnel_schlick(cos_i, albedo);
                }
                if (m.kind == 3.0)
                {
                    int param_29 = hit.material;
                    int param_30 = hit.material;
                    float param_31 = cos_i;
                    vec3 param_32 = sb_metal_n(param_29);
                    vec3 param_33 = sb_metal_k(param_30);
                    coeff *= sb_fresnel_conductor(param_31, param_32, param_33);
                }
                ray = Ray(p + (n * lift), normalize(reflected));
            }
        }
        if (!alive)
        {
            if (stack_size == 0)
            {
                break;
            }
            stack_size--;
            for (int i_2 = 0; i_2 < 4; i_2++)
            {
                if (i_2 == stack_size)
                {
                    ray = stack[i_2].ray;
                    coeff = stack[i_2].coeff;
                }
            }
            int top_bit = 0;
            for (int k = 2; k < 6; k++)
            {
                int bit = sb_level_bit(k);
                if (pending_levels >= bit)
                {
                    level = k;
                    top_bit = bit;
                }
            }
            pending_levels -= top_bit;
        }
    }
    return color;
}

vec3 sb_apply_color_mode(vec3 c)
{
    vec3 r = c;
    if (cfg_color_mode == 1)
    {
        r = c.zxz;
    }
    if (cfg_color_mode == 2)
    {
        r = c.zxx;
    }
    if (cfg_color_mode == 3)
    {
        r = c.xzz;
    }
    if (cfg_color_mode == 4)
    {
        r = c.yyx;
    }
    return r;
}

void main()
{
    vec3 color = sb_trace(sb_camera_ray(v_ray));
    if (any(notEqual(color, color)))
    {
        discard;
    }
    frag_color = vec4(sb_apply_color_mode(clamp(color, vec3(0.0), vec3(1.0))), 1.0);
}

