#version 330
struct G{float d;vec3 z;int D;vec2 w;vec3 F;float E;};
struct g{vec3 y;vec3 h;};
struct N{vec3 r;float K;float di;float dh;float Z;vec3 f;vec3 o;int bb;int by;};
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
g cO(vec3 ci){return g(u_eye,normalize(ci));}
G c8(){return G(1e30,vec3(0.,1.,0.),-1,vec2(0.),vec3(1.,0.,0.),0.);}
vec4 bM(int a){return b1[a];}
vec3 da(vec3 x,vec3 h,float aQ){float aJ=abs(aQ);float aC=0.;if(aJ<2048.){aC=1.;}else{float aD=0.;if(aJ<32768.){aD=16.;}else{aD=(aJ<524288.)?256.:4096.;}aC=aD;}float q=aC;float aR=floor(aQ/q)*q;vec3 bi=floor(h*4096.)*.00024414062;return(x+(bi*aR))+(((h-bi)*aR)+(h*(aQ-aR)));}
float bN(vec3 x,vec3 ac,float m,float bz,float l){float bm=bz-dot(ac,ac);float d=1e30;if(bm>=0.){float i=dot(x,x)-bz;float q=m+(((m>=0.)?1.:(-1.))*sqrt(bm));float aE=0.;if(q!=0.){aE=i/q;}else{aE=0.;}float bQ=aE;float bR=q;float bx=min(bQ,bR);float bp=max(bQ,bR);float aF=0.;if(bx>l){aF=bx;}else{aF=(bp>l)?bp:1e30;}d=aF;}return d;}
float bF(g b,vec4 k,float l){vec3 x=b.y-k.xyz;float m=-dot(x,b.h);return bN(x,da(x,b.h,m),m,k.w*k.w,l);}
bool ae(float d,float bh,float R){return d<(bh-(3.8146973e-6*max(bh,R)));}
void aV(inout G c,float d,vec3 z,int D,vec2 w,vec3 F){c.d=d;c.z=z;c.D=D;c.w=w;c.F=F;c.E=0.;}
void bK(inout G c,g b,float d,vec4 k,int D){aV(c,d,((b.y+(b.h*d))-k.xyz)/vec3(k.w),D,vec2(-1.),vec3(0.));c.E=k.w;}
int dd(int a){return b2[a];}
vec4 c4(int a){return b3[a];}
vec4 c6(int a){return b4[a];}
vec4 c7(int a){return b5[a];}
vec4 bJ(int a){vec4 bg=c4(a);vec4 M=c6(a);vec4 j=c7(a);float be=(M.w*u_time)+j.w;return vec4((bg.xyz+(M.xyz*cos(be)))+(j.xyz*sin(be)),bg.w);}
int c5(int a){return b6[a];}
vec3 bC(int a){return b8[a];}
vec4 bB(int a){return b7[a];}
float cW(g b,vec4 aP,float l){float bj=dot(aP.xyz,b.h);float d=1e30;if(abs(bj)>1e-12){float bY=(aP.w-dot(aP.xyz,b.y))/bj;d=(bY>l)?bY:1e30;}return d;}
float bE(g b,vec4 Y,vec3 z,float l){float d=cW(b,vec4(z,dot(z,Y.xyz)),l);if(d<1e30){vec3 q=(b.y-Y.xyz)+(b.h*d);d=(dot(q,q)<=(Y.w*Y.w))?d:1e30;}return d;}
int cP(int a){return b9[a];}
mat3 bO(int a){return ca[a];}
vec3 af(vec3 j,int L){vec3 aG=vec3(0.);if(L==0){aG=j.yzx;}else{vec3 aH=vec3(0.);if(L==1){aH=j.zxy;}else{aH=j;}aG=aH;}return aG;}
float aS(vec2 p,vec2 q){bool a3=p.x>q.x;bool al=false;if(!a3){bool a4=p.x==q.x;bool ak=false;if(a4){ak=p.y>q.y;}else{ak=a4;}al=ak;}else{al=a3;}bool aX=al;vec2 bu=aX?q:p;vec2 bs=aX?p:q;float bo=(bu.x*bs.y)-(bu.y*bs.x);float am=0.;if(aX){am=-bo;}else{am=bo;}return am;}
float bH(g b,vec3 dk,vec3 cj,vec3 ck,float l){vec3 O=abs(b.h);int an=0;if(O.x>O.y){an=(O.x>O.z)?0:2;}else{an=(O.y>O.z)?1:2;}int L=an;vec3 t=af(b.h,L);vec3 I=af(dk-b.y,L);vec3 m=I+af(cj,L);vec3 i=I+af(ck,L);if(t.z<0.){t=t.yxz;I=I.yxz;m=m.yxz;i=i.yxz;}float aY=t.x/t.z;float aZ=t.y/t.z;float dj=1./t.z;vec2 bc=I.xy-(vec2(aY,aZ)*I.z);vec2 bf=m.xy-(vec2(aY,aZ)*m.z);vec2 J=i.xy-(vec2(aY,aZ)*i.z);float M=aS(J,bf);float j=aS(bc,J);float aj=aS(bf,bc);float d=1e30;bool a5=((M<0.)||(j<0.))||(aj<0.);bool ao=false;
if(a5){ao=((M>0.)||(j>0.))||(aj>0.);}else{ao=a5;}bool cs=ao;float bk=(M+j)+aj;if((!cs)&&(bk!=0.)){float bZ=((((M*I.z)+(j*m.z))+(aj*i.z))*dj)/bk;d=(bZ>l)?bZ:1e30;}return d;}
int dg(int a){return cb[a];}
vec2 bA(vec3 t){return vec2(.5+(atan(t.z,t.x)/6.2831855),acos(clamp(t.y,-1.,1.))/3.1415927);}
vec3 de(vec3 f){vec3 d=vec3(-f.z,0.,f.x);float bt=dot(d,d);vec3 ap=vec3(0.);if(bt>1e-12){ap=d*inversesqrt(bt);}else{ap=vec3(1.,0.,0.);}return ap;}
void cR(inout G c){if(all(equal(c.F,vec3(0.)))){c.w=bA(c.z);c.F=de(c.z);}}
G cQ(g b){G c=c8();float l=0.;vec3 aI=abs(b.y);float R=max(aI.x,max(aI.y,aI.z));int aW=-1;for(int a=0;a<8;a++){vec4 k=bM(a);float d=bF(b,k,l);if(ae(d,c.d,R)){bK(c,b,d,k,0);aW=a;}}if(aW>=0){c.D=dd(aW);}for(int v=0;v<2;v++){vec4 bP=bJ(v);float bS=bF(b,bP,l);if(ae(bS,c.d,R)){bK(c,b,bS,bP,c5(v));}}for(int n=0;n<1;n++){vec3 f=bC(n);float bT=bE(b,bB(n),f,l);if(ae(bT,c.d,R)){aV(c,bT,f,cP(n),vec2(0.),vec3(1.,0.,0.));}}int a1=-1;for(int H=0;H<2;H++){mat3 B=bO(H);float bU=bH(b,B[0],B[1],B[2],l);if(ae(bU,c.d,R)){
aV(c,bU,normalize(cross(B[1],B[2])),0,vec2(0.),normalize(B[1]));a1=H;}}if(a1>=0){c.D=dg(a1);}cR(c);return c;}
bool aU(int cq){return cq!=0;}
vec4 cV(int a){return cg[a];}
vec4 cU(int a){return ch[a];}
vec3 cT(g b,float cp){vec3 br=vec3(0.);for(int a=0;a<1;a++){vec4 k=cV(a);vec4 s=cU(a);vec3 bV=k.xyz-b.y;float a0=dot(bV,b.h);bool a7=a0>0.;bool aw=false;if(a7){aw=a0<(cp+k.w);}else{aw=a7;}if(aw){vec3 ac=bV-(b.h*a0);float t=max(length(ac)-k.w,0.);float a2=clamp(1.-(t/s.w),0.,1.);br+=(s.xyz*((a2*a2)*a2));}}return br;}
vec3 db(vec2 w){return texture(t_sky,w).xyz;}
vec3 cN(vec3 h){return db(bA(h));}
vec4 cZ(int a){return cc[a];}
vec4 c2(int a){return cd[a];}
vec4 c1(int a){return ce[a];}
vec4 c0(int a){return cf[a];}
N c3(int P){N e=N(vec3(0.),0.,0.,1.,1.,vec3(1.),vec3(0.),-1,-1);if((P>=0)&&(P<11)){vec4 r=cZ(P);vec4 V=c2(P);vec4 f=c1(P);vec4 o=c0(P);e=N(r.xyz,r.w,V.x,V.y,V.z,f.xyz,o.xyz,int(f.w),int(o.w));}return e;}
vec3 bL(int ag,vec2 w){vec3 i=vec3(1.);if(ag==0){i=texture(t_earth,w).xyz;}if(ag==1){i=texture(t_earth_normal,w).xyz;}if(ag==2){i=texture(t_moon,w).xyz;}if(ag==3){i=texture(t_moon_normal,w).xyz;}return i;}
vec3 cM(vec3 f,vec3 F,vec3 cl){vec3 e=normalize((cl*2.)-vec3(1.));vec3 d=normalize(F-(f*dot(f,F)));vec3 m=cross(d,f);return normalize(((d*e.x)+(m*e.y))+(f*e.z));}
vec3 cY(int a){vec3 j=vec3(0.);if(a==0){j=vec3(10.,12.,-2.);}if(a==1){j=vec3(-10.,9.,-6.);}if(a==2){j=vec3(-30.,22.,-72.);}return j;}
vec3 aT(vec3 p,vec3 f,vec3 cn,float E){vec3 e=max(abs(p),abs(cn));return p+(f*max(1e-30,3.8146973e-6*max(max(e.x,max(e.y,e.z)),E)));}
float bG(g b,vec4 k,float l){vec3 x=b.y-k.xyz;float m=-dot(x,b.h);return bN(x,x+(b.h*m),m,k.w*k.w,l);}
bool c9(g b,float aa){bool u=false;for(int a=0;a<7;a++){bool aq=false;if(!u){int ct=a;g cu=b;vec4 cz=bM(ct);float cA=0.;aq=bG(cu,cz,cA)<aa;}else{aq=u;}u=aq;}for(int v=0;v<2;v++){bool ar=false;if(!u){int cB=v;g cC=b;vec4 cD=bJ(cB);float cE=0.;ar=bG(cC,cD,cE)<aa;}else{ar=u;}u=ar;}for(int n=0;n<1;n++){bool as=false;if(!u){int cF=n;int cG=n;g cv=b;vec4 cw=bB(cF);vec3 cx=bC(cG);float cy=0.;as=bE(cv,cw,cx,cy)<aa;}else{as=u;}u=as;}for(int H=0;H<2;H++){mat3 B=bO(H);bool at=false;if(!u){at=bH(b,B[0],B[1],B[2],0.)<aa;
}else{at=u;}u=at;}return u;}
vec3 cX(int a){vec3 j=vec3(0.);if(a==0){j=vec3(.75);}if(a==1){j=vec3(.35,.3,.25);}if(a==2){j=vec3(.45,.4,.3);}return j;}
vec3 dc(g b,vec3 p,vec3 f,float E,N e,vec3 r){if(e.K==4.){return r;}bvec3 au=bvec3(e.K==0.);vec3 bl=vec3(au.x?r.x:vec3(0.).x,au.y?r.y:vec3(0.).y,au.z?r.z:vec3(0.).z);vec3 s=vec3(.12,.12,.14)*bl;for(int a=0;a<3;a++){vec3 bW=cY(a)-p;float bn=length(bW);vec3 aN=bW/vec3(bn);float bw=dot(f,aN);if(bw>0.){float b0=1.;bool a6=aU(cfg_shadows);bool av=false;if(a6){av=c9(g(aT(p,f,b.y,E),aN),bn);}else{av=a6;}if(av){b0=0.;}vec3 co=normalize(aN-b.h);float V=e.di*pow(max(dot(f,co),0.),e.dh);s+=((cX(a)*b0)*((bl*bw)+vec3(V)));
}}return s;}
vec3 bD(float aL,vec3 T){float e=clamp(1.-aL,0.,1.);float bv=e*e;return T+((vec3(1.)-T)*((bv*bv)*e));}
int bI(int Q){int S=1;for(int o=1;o<6;o++){if(o<=Q){S*=2;}}return S;}
vec3 cS(float aL,vec3 f,vec3 o){float i=clamp(aL,0.,1.);float J=i*i;vec3 ab=(f*f)+(o*o);vec3 ai=(f*2.)*i;vec3 cK=((ab-ai)+vec3(J))/((ab+ai)+vec3(J));vec3 cJ=(((ab*J)-ai)+vec3(1.))/(((ab*J)+ai)+vec3(1.));return(cK+cJ)*.5;}
vec3 df(g cH){vec3 s=vec3(0.);g b=cH;vec3 A=vec3(1.);int Q=1;C ah[4]=C[](C(g(vec3(0.),vec3(0.)),vec3(0.)),C(g(vec3(0.),vec3(0.)),vec3(0.)),C(g(vec3(0.),vec3(0.)),vec3(0.)),C(g(vec3(0.),vec3(0.)),vec3(0.)));for(int a=0;a<4;a++){ah[a]=C(g(vec3(0.),vec3(0.,0.,1.)),vec3(0.));}int W=0;int aO=0;vec3 ax=vec3(0.);float aA=0.;float aB=0.;for(int ba=0;ba<31;ba++){bool bd=false;G c=cQ(b);if(aU(cfg_glow)){s+=(A*cT(b,c.d));}if(c.D<0){s+=(A*cN(b.h));}else{N e=c3(c.D);vec3 p=b.y+(b.h*c.d);bool aM=dot(b.h,c.z)<0.;
if(aM){ax=c.z;}else{ax=-c.z;}vec3 f=ax;vec3 r=e.r;if(e.bb>=0){r*=bL(e.bb,c.w);}bool a8=aU(cfg_normal_maps);bool ay=false;if(a8){ay=e.by>=0;}else{ay=a8;}if(ay){f=cM(f,c.F,bL(e.by,c.w));}s+=(A*dc(b,p,f,c.E,e,r));float aK=clamp(-dot(b.h,f),0.,1.);bool a9=Q<cfg_depth;bool X=false;if(a9){X=e.K!=0.;}else{X=a9;}bool az=false;if(X){az=e.K!=4.;}else{az=X;}if(az){bd=true;Q++;vec3 cI=reflect(b.h,f);if(e.K==2.){if(aM){aA=1./e.Z;}else{aA=e.Z;}float cm=aA;vec3 ad=refract(b.h,f,cm);if(dot(ad,ad)>0.){float T=(e.Z-1.)/(e.Z+1.);
if(aM){aB=aK;}else{aB=clamp(-dot(normalize(ad),f),0.,1.);}vec3 bq=bD(aB,vec3(T*T));C cr=C(g(aT(p,-f,b.y,c.E),normalize(ad)),(A*(vec3(1.)-bq))*r);for(int v=0;v<4;v++){if(v==W){ah[v]=cr;}}W++;aO+=bI(Q);A*=bq;}}if(e.K==1.){A*=bD(aK,r);}if(e.K==3.){A*=cS(aK,e.f,e.o);}b=g(aT(p,f,b.y,c.E),normalize(cI));}}if(!bd){if(W==0){break;}W--;for(int n=0;n<4;n++){if(n==W){b=ah[n].b;A=ah[n].A;}}int bX=0;for(int o=2;o<6;o++){int S=bI(o);if(aO>=S){Q=o;bX=S;}}aO-=bX;}}return s;}
vec3 cL(vec3 i){vec3 U=i;if(cfg_color_mode==1){U=i.zxz;}if(cfg_color_mode==2){U=i.zxx;}if(cfg_color_mode==3){U=i.xzz;}if(cfg_color_mode==4){U=i.yyx;}return U;}
void main(){vec3 s=df(cO(v_ray));if(any(notEqual(s,s))){discard;}frag_color=vec4(cL(clamp(s,vec3(0.),vec3(1.))),1.);}
