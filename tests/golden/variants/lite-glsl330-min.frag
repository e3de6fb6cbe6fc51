#version 330
struct G{float d;vec3 z;int D;vec2 w;vec3 F;float E;};
struct g{vec3 y;vec3 h;};
struct N{vec3 r;float K;float dl;float dk;float Z;vec3 f;vec3 o;int bb;int by;};
const vec4 b1[8]=vec4[](vec4(0.,-1.4,-12.,1.5),vec4(3.2,-2.,-10.8,1.),vec4(-2.8,-2.,-10.,1.),vec4(1.6,-2.4,-8.4,.6),vec4(-4.5,-2.2,-14.,.8),vec4(-.4,-2.5,-7.8,.5),vec4(-1.8,-2.6,-7.2,.4),vec4(-30.,22.,-72.,5.));
const int b2[8]=int[](1,4,3,6,8,0,10,9);
const vec4 b3[2]=vec4[](vec4(0.,-.8,-12.,.4),vec4(4.8,-1.5,-14.5,.8));
const vec4 b4[2]=vec4[](vec4(2.6,0.,0.,.31415927),vec4(0.,0.,0.,1.5707964));
const vec4 b5[2]=vec4[](vec4(0.,0.,-2.6,0.),vec4(0.,.6,0.,0.));
const int b6[2]=int[](7,5);
const vec4 b7[1]=vec4[](vec4(0.,-3.,-12.,9.));
const vec3 b8[1]=vec3[](vec3(0.,1.,0.));
const int b9[1]=int[](2);
const mat3 ca[2]=mat3[](mat3(vec3(-4.5,-3.,-18.),vec3(9.,0.,0.),vec3(9.,5.,0.)),mat3(vec3(-4.5,-3.,-18.),vec3(9.,5.,0.),vec3(0.,5.,0.)));
const int cb[2]=int[](6,6);
const vec4 cc[11]=vec4[](vec4(.15,.3,.85,0.),vec4(1.,1.,1.,0.),vec4(.5,.55,.6,0.),vec4(.96,.98,1.,2.),vec4(1.,1.,1.,3.),vec4(.15,.7,.2,0.),vec4(.9,.9,.92,1.),vec4(1.,1.,1.,0.),vec4(.85,.15,.12,0.),vec4(1.,.92,.65,4.),vec4(.9,.9,.9,0.));
const vec4 cd[11]=vec4[](vec4(.5,30.,1.5,0.),vec4(.25,40.,1.5,0.),vec4(.1,30.,1.5,0.),vec4(.9,80.,1.5,0.),vec4(.8,60.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.6,30.,1.5,0.),vec4(.05,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.));
const vec4 ce[11]=vec4[](vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,0.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(.143,.374,1.442,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,2.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.));
const vec4 cf[11]=vec4[](vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(3.983,2.385,1.603,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,3.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.));
const vec4 cg[1]=vec4[](vec4(-30.,22.,-72.,5.));
const vec4 ch[1]=vec4[](vec4(1.,.65,.25,14.));
struct C{g b;vec3 A;};
uniform sampler2D t_sky;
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
layout(location=0)out vec4 frag_color;
g cQ(vec3 ci){return g(u_eye,normalize(ci));}
G da(){return G(1e30,vec3(0.,1.,0.),-1,vec2(0.),vec3(1.,0.,0.),0.);}
vec4 bM(int a){return b1[a];}
vec3 dc(vec3 x,vec3 h,float aQ){float aJ=abs(aQ);float aD=0.;if(aJ<2048.){aD=1.;}else{float aE=0.;if(aJ<32768.){aE=16.;}else{aE=(aJ<524288.)?256.:4096.;}aD=aE;}float q=aD;float aR=floor(aQ/q)*q;vec3 bi=floor(h*4096.)*.00024414062;return(x+(bi*aR))+(((h-bi)*aR)+(h*(aQ-aR)));}
float bN(vec3 x,vec3 ac,float m,float bz,float l){float bm=bz-dot(ac,ac);float d=1e30;if(bm>=0.){float i=dot(x,x)-bz;float q=m+(((m>=0.)?1.:(-1.))*sqrt(bm));float aF=0.;if(q!=0.){aF=i/q;}else{aF=0.;}float bQ=aF;float bR=q;float bx=min(bQ,bR);float bp=max(bQ,bR);float aG=0.;if(bx>l){aG=bx;}else{aG=(bp>l)?bp:1e30;}d=aG;}return d;}
float bF(g b,vec4 k,float l){vec3 x=b.y-k.xyz;float m=-dot(x,b.h);return bN(x,dc(x,b.h,m),m,k.w*k.w,l);}
bool ae(float d,float bh,float R){return d<(bh-(3.8146973e-6*max(bh,R)));}
void aV(inout G c,float d,vec3 z,int D,vec2 w,vec3 F){c.d=d;c.z=z;c.D=D;c.w=w;c.F=F;c.E=0.;}
void bK(inout G c,g b,float d,vec4 k,int D){aV(c,d,((b.y+(b.h*d))-k.xyz)/vec3(k.w),D,vec2(-1.),vec3(0.));c.E=k.w;}
int df(int a){return b2[a];}
vec4 c6(int a){return b3[a];}
vec4 c8(int a){return b4[a];}
vec4 c9(int a){return b5[a];}
vec4 dg(vec3 cj,float cJ){return vec4(cj,cJ);}
vec4 bJ(int a){vec4 bg=c6(a);vec4 M=c8(a);vec4 j=c9(a);float be=(M.w*u_time)+j.w;return dg((bg.xyz+(M.xyz*cos(be)))+(j.xyz*sin(be)),bg.w);}
int c7(int a){return b6[a];}
vec3 bC(int a){return b8[a];}
vec4 bB(int a){return b7[a];}
float cY(g b,vec4 aP,float l){float bj=dot(aP.xyz,b.h);float d=1e30;if(abs(bj)>1e-12){float bY=(aP.w-dot(aP.xyz,b.y))/bj;d=(bY>l)?bY:1e30;}return d;}
float bE(g b,vec4 Y,vec3 z,float l){float d=cY(b,vec4(z,dot(z,Y.xyz)),l);if(d<1e30){vec3 q=(b.y-Y.xyz)+(b.h*d);d=(dot(q,q)<=(Y.w*Y.w))?d:1e30;}return d;}
int cR(int a){return b9[a];}
mat3 bO(int a){return ca[a];}
vec3 af(vec3 j,int L){vec3 aH=vec3(0.);if(L==0){aH=j.yzx;}else{vec3 ak=vec3(0.);if(L==1){ak=j.zxy;}else{ak=j;}aH=ak;}return aH;}
float aS(vec2 p,vec2 q){bool a3=p.x>q.x;bool am=false;if(!a3){bool a4=p.x==q.x;bool al=false;if(a4){al=p.y>q.y;}else{al=a4;}am=al;}else{am=a3;}bool aX=am;vec2 bu=aX?q:p;vec2 bs=aX?p:q;float bo=(bu.x*bs.y)-(bu.y*bs.x);float an=0.;if(aX){an=-bo;}else{an=bo;}return an;}
float bH(g b,vec3 dn,vec3 ck,vec3 cl,float l){vec3 O=abs(b.h);int ao=0;if(O.x>O.y){ao=(O.x>O.z)?0:2;}else{ao=(O.y>O.z)?1:2;}int L=ao;vec3 t=af(b.h,L);vec3 I=af(dn-b.y,L);vec3 m=I+af(ck,L);vec3 i=I+af(cl,L);if(t.z<0.){t=t.yxz;I=I.yxz;m=m.yxz;i=i.yxz;}float aY=t.x/t.z;float aZ=t.y/t.z;float dm=1./t.z;vec2 bc=I.xy-(vec2(aY,aZ)*I.z);vec2 bf=m.xy-(vec2(aY,aZ)*m.z);vec2 J=i.xy-(vec2(aY,aZ)*i.z);float M=aS(J,bf);float j=aS(bc,J);float aj=aS(bf,bc);float d=1e30;bool a5=((M<0.)||(j<0.))||(aj<0.);bool ap=false;
if(a5){ap=((M>0.)||(j>0.))||(aj>0.);}else{ap=a5;}bool ct=ap;float bk=(M+j)+aj;if((!ct)&&(bk!=0.)){float bZ=((((M*I.z)+(j*m.z))+(aj*i.z))*dm)/bk;d=(bZ>l)?bZ:1e30;}return d;}
int dj(int a){return cb[a];}
vec2 bA(vec3 t){return vec2(.5+(atan(t.z,t.x)/6.2831855),acos(clamp(t.y,-1.,1.))/3.1415927);}
vec3 dh(vec3 f){vec3 d=vec3(-f.z,0.,f.x);float bt=dot(d,d);vec3 aq=vec3(0.);if(bt>1e-12){aq=d*inversesqrt(bt);}else{aq=vec3(1.,0.,0.);}return aq;}
void cT(inout G c){if(all(equal(c.F,vec3(0.)))){c.w=bA(c.z);c.F=dh(c.z);}}
G cS(g b){G c=da();float l=0.;vec3 aI=abs(b.y);float R=max(aI.x,max(aI.y,aI.z));int aW=-1;for(int a=0;a<8;a++){vec4 k=bM(a);float d=bF(b,k,l);if(ae(d,c.d,R)){bK(c,b,d,k,0);aW=a;}}if(aW>=0){c.D=df(aW);}for(int v=0;v<2;v++){vec4 bP=bJ(v);float bS=bF(b,bP,l);if(ae(bS,c.d,R)){bK(c,b,bS,bP,c7(v));}}for(int n=0;n<1;n++){vec3 f=bC(n);float bT=bE(b,bB(n),f,l);if(ae(bT,c.d,R)){aV(c,bT,f,cR(n),vec2(0.),vec3(1.,0.,0.));}}int a1=-1;for(int H=0;H<2;H++){mat3 B=bO(H);float bU=bH(b,B[0],B[1],B[2],l);if(ae(bU,c.d,R)){
aV(c,bU,normalize(cross(B[1],B[2])),0,vec2(0.),normalize(B[1]));a1=H;}}if(a1>=0){c.D=dj(a1);}cT(c);return c;}
bool aU(int cr){return cr!=0;}
vec4 cX(int a){return cg[a];}
vec4 cW(int a){return ch[a];}
vec3 cV(g b,float cq){vec3 br=vec3(0.);for(int a=0;a<1;a++){vec4 k=cX(a);vec4 s=cW(a);vec3 bV=k.xyz-b.y;float a0=dot(bV,b.h);bool a7=a0>0.;bool ax=false;if(a7){ax=a0<(cq+k.w);}else{ax=a7;}if(ax){vec3 ac=bV-(b.h*a0);float t=max(length(ac)-k.w,0.);float a2=clamp(1.-(t/s.w),0.,1.);br+=(s.xyz*((a2*a2)*a2));}}return br;}
vec3 dd(vec2 w){return texture(t_sky,w).xyz;}
vec3 cP(vec3 h){return dd(bA(h));}
vec4 c1(int a){return cc[a];}
vec4 c4(int a){return cd[a];}
vec4 c3(int a){return ce[a];}
vec4 c2(int a){return cf[a];}
N c5(int P){N e=N(vec3(0.),0.,0.,1.,1.,vec3(1.),vec3(0.),-1,-1);if((P>=0)&&(P<11)){vec4 r=c1(P);vec4 V=c4(P);vec4 f=c3(P);vec4 o=c2(P);e=N(r.xyz,r.w,V.x,V.y,V.z,f.xyz,o.xyz,int(f.w),int(o.w));}return e;}
vec3 bL(int ag,vec2 w){vec3 i=vec3(1.);if(ag==0){i=texture(t_earth,w).xyz;}if(ag==1){i=texture(t_earth_normal,w).xyz;}if(ag==2){i=texture(t_moon,w).xyz;}if(ag==3){i=texture(t_moon_normal,w).xyz;}return i;}
vec3 cO(vec3 f,vec3 F,vec3 cm){vec3 e=normalize((cm*2.)-vec3(1.));vec3 d=normalize(F-(f*dot(f,F)));vec3 m=cross(d,f);return normalize(((d*e.x)+(m*e.y))+(f*e.z));}
vec3 c0(int a){vec3 j=vec3(0.);if(a==0){j=vec3(10.,12.,-2.);}if(a==1){j=vec3(-10.,9.,-6.);}if(a==2){j=vec3(-30.,22.,-72.);}return j;}
vec3 aT(vec3 p,vec3 f,vec3 co,float E){vec3 e=max(abs(p),abs(co));return p+(f*max(1e-30,3.8146973e-6*max(max(e.x,max(e.y,e.z)),E)));}
float bG(g b,vec4 k,float l){vec3 x=b.y-k.xyz;float m=-dot(x,b.h);return bN(x,x+(b.h*m),m,k.w*k.w,l);}
bool db(g b,float aa){bool u=false;for(int a=0;a<7;a++){bool ar=false;if(!u){int cu=a;g cv=b;vec4 cA=bM(cu);float cB=0.;ar=bG(cv,cA,cB)<aa;}else{ar=u;}u=ar;}for(int v=0;v<2;v++){bool as=false;if(!u){int cC=v;g cD=b;vec4 cE=bJ(cC);float cF=0.;as=bG(cD,cE,cF)<aa;}else{as=u;}u=as;}for(int n=0;n<1;n++){bool at=false;if(!u){int cG=n;int cH=n;g cw=b;vec4 cx=bB(cG);vec3 cy=bC(cH);float cz=0.;at=bE(cw,cx,cy,cz)<aa;}else{at=u;}u=at;}for(int H=0;H<2;H++){mat3 B=bO(H);bool au=false;if(!u){au=bH(b,B[0],B[1],B[2],0.)<aa;
}else{au=u;}u=au;}return u;}
vec3 cZ(int a){vec3 j=vec3(0.);if(a==0){j=vec3(.75);}if(a==1){j=vec3(.35,.3,.25);}if(a==2){j=vec3(.45,.4,.3);}return j;}
vec3 de(g b,vec3 p,vec3 f,float E,N e,vec3 r){if(e.K==4.){return r;}bvec3 av=bvec3(e.K==0.);vec3 bl=vec3(av.x?r.x:vec3(0.).x,av.y?r.y:vec3(0.).y,av.z?r.z:vec3(0.).z);vec3 s=vec3(.12,.12,.14)*bl;for(int a=0;a<3;a++){vec3 bW=c0(a)-p;float bn=length(bW);vec3 aN=bW/vec3(bn);float bw=dot(f,aN);if(bw>0.){float b0=1.;bool a6=aU(cfg_shadows);bool aw=false;if(a6){aw=db(g(aT(p,f,b.y,E),aN),bn);}else{aw=a6;}if(aw){b0=0.;}vec3 cp=normalize(aN-b.h);float V=e.dl*pow(max(dot(f,cp),0.),e.dk);s+=((cZ(a)*b0)*((bl*bw)+vec3(V)));
}}return s;}
vec3 bD(float aL,vec3 T){float e=clamp(1.-aL,0.,1.);float bv=e*e;return T+((vec3(1.)-T)*((bv*bv)*e));}
int bI(int Q){int S=1;for(int o=1;o<6;o++){if(o<=Q){S*=2;}}return S;}
vec3 cU(float aL,vec3 f,vec3 o){float i=clamp(aL,0.,1.);float J=i*i;vec3 ab=(f*f)+(o*o);vec3 ai=(f*2.)*i;vec3 cM=((ab-ai)+vec3(J))/((ab+ai)+vec3(J));vec3 cL=(((ab*J)-ai)+vec3(1.))/(((ab*J)+ai)+vec3(1.));return(cM+cL)*.5;}
vec3 di(g cI){vec3 s=vec3(0.);g b=cI;vec3 A=vec3(1.);int Q=1;C ah[4]=C[](C(g(vec3(0.),vec3(0.)),vec3(0.)),C(g(vec3(0.),vec3(0.)),vec3(0.)),C(g(vec3(0.),vec3(0.)),vec3(0.)),C(g(vec3(0.),vec3(0.)),vec3(0.)));for(int a=0;a<4;a++){ah[a]=C(g(vec3(0.),vec3(0.,0.,1.)),vec3(0.));}int W=0;int aO=0;vec3 ay=vec3(0.);float aB=0.;float aC=0.;for(int ba=0;ba<31;ba++){bool bd=false;G c=cS(b);if(aU(cfg_glow)){s+=(A*cV(b,c.d));}if(c.D<0){s+=(A*cP(b.h));}else{N e=c5(c.D);vec3 p=b.y+(b.h*c.d);bool aM=dot(b.h,c.z)<0.;
if(aM){ay=c.z;}else{ay=-c.z;}vec3 f=ay;vec3 r=e.r;if(e.bb>=0){r*=bL(e.bb,c.w);}bool a8=aU(cfg_normal_maps);bool az=false;if(a8){az=e.by>=0;}else{az=a8;}if(az){f=cO(f,c.F,bL(e.by,c.w));}s+=(A*de(b,p,f,c.E,e,r));float aK=clamp(-dot(b.h,f),0.,1.);bool a9=Q<cfg_depth;bool X=false;if(a9){X=e.K!=0.;}else{X=a9;}bool aA=false;if(X){aA=e.K!=4.;}else{aA=X;}if(aA){bd=true;Q++;vec3 cK=reflect(b.h,f);if(e.K==2.){if(aM){aB=1./e.Z;}else{aB=e.Z;}float cn=aB;vec3 ad=refract(b.h,f,cn);if(dot(ad,ad)>0.){float T=(e.Z-1.)/(e.Z+1.);
if(aM){aC=aK;}else{aC=clamp(-dot(normalize(ad),f),0.,1.);}vec3 bq=bD(aC,vec3(T*T));C cs=C(g(aT(p,-f,b.y,c.E),normalize(ad)),(A*(vec3(1.)-bq))*r);for(int v=0;v<4;v++){if(v==W){ah[v]=cs;}}W++;aO+=bI(Q);A*=bq;}}if(e.K==1.){A*=bD(aK,r);}if(e.K==3.){A*=cU(aK,e.f,e.o);}b=g(aT(p,f,b.y,c.E),normalize(cK));}}if(!bd){if(W==0){break;}W--;for(int n=0;n<4;n++){if(n==W){b=ah[n].b;A=ah[n].A;}}int bX=0;for(int o=2;o<6;o++){int S=bI(o);if(aO>=S){Q=o;bX=S;}}aO-=bX;}}return s;}
vec3 cN(vec3 i){vec3 U=i;if(cfg_color_mode==1){U=i.zxz;}if(cfg_color_mode==2){U=i.zxx;}if(cfg_color_mode==3){U=i.xzz;}if(cfg_color_mode==4){U=i.yyx;}return U;}
void main(){vec3 s=di(cQ(v_ray));if(any(notEqual(s,s))){discard;}frag_color=vec4(cN(clamp(s,vec3(0.),vec3(1.))),1.);}
