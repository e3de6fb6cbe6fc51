#version 330
struct G{float d;vec3 A;int y;vec2 w;vec3 F;float V;};
struct h{vec3 C;vec3 g;};
struct O{vec3 r;float K;float dA;float dz;int bi;int bF;};
const vec4 cb[8]=vec4[](vec4(0.,-1.4,-12.,1.5),vec4(3.2,-2.,-10.8,1.),vec4(-2.8,-2.,-10.,1.),vec4(1.6,-2.4,-8.4,.6),vec4(-4.5,-2.2,-14.,.8),vec4(-.4,-2.5,-7.8,.5),vec4(-1.8,-2.6,-7.2,.4),vec4(-30.,22.,-72.,5.));
const int cc[8]=int[](1,4,3,6,8,0,10,9);
const vec4 cd[2]=vec4[](vec4(0.,-.8,-12.,.4),vec4(4.8,-1.5,-14.5,.8));
const vec4 ce[2]=vec4[](vec4(2.6,0.,0.,.31415927),vec4(0.,0.,0.,1.5707964));
const vec4 cf[2]=vec4[](vec4(0.,0.,-2.6,0.),vec4(0.,.6,0.,0.));
const int cg[2]=int[](7,5);
const vec4 ch[1]=vec4[](vec4(0.,-3.,-12.,9.));
const vec3 ci[1]=vec3[](vec3(0.,1.,0.));
const int cj[1]=int[](2);
const mat3 ck[2]=mat3[](mat3(vec3(-4.5,-3.,-18.),vec3(9.,0.,0.),vec3(9.,5.,0.)),mat3(vec3(-4.5,-3.,-18.),vec3(9.,5.,0.),vec3(0.,5.,0.)));
const int cl[2]=int[](6,6);
const vec4 cm[11]=vec4[](vec4(.15,.3,.85,0.),vec4(1.,1.,1.,0.),vec4(.5,.55,.6,0.),vec4(.96,.98,1.,2.),vec4(1.,1.,1.,3.),vec4(.15,.7,.2,0.),vec4(.9,.9,.92,1.),vec4(1.,1.,1.,0.),vec4(.85,.15,.12,0.),vec4(1.,.92,.65,4.),vec4(.9,.9,.9,0.));
const vec4 cn[11]=vec4[](vec4(.5,30.,1.5,0.),vec4(.25,40.,1.5,0.),vec4(.1,30.,1.5,0.),vec4(.9,80.,1.5,0.),vec4(.8,60.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.6,30.,1.5,0.),vec4(.05,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.));
const vec4 co[11]=vec4[](vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,0.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(.143,.374,1.442,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,2.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.));
const vec4 cp[11]=vec4[](vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(3.983,2.385,1.603,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,3.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.));
const vec4 cq[1]=vec4[](vec4(-30.,22.,-72.,5.));
const vec4 cr[1]=vec4[](vec4(1.,.65,.25,14.));
struct E{h b;vec3 B;};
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
h c3(vec3 ct){return h(u_eye,normalize(ct));}
G dn(){return G(1e30,vec3(0.,1.,0.),-1,vec2(0.),vec3(1.,0.,0.),0.);}
vec4 bW(int a){return cb[a];}
vec3 dr(vec3 x,vec3 g,float aY){float aO=abs(aY);float aJ=0.;if(aO<2048.){aJ=1.;}else{float aK=0.;if(aO<32768.){aK=16.;}else{aK=(aO<524288.)?256.:4096.;}aJ=aK;}float q=aJ;float aZ=floor(aY/q)*q;vec3 bp=floor(g*4096.)*.00024414062;return(x+(bp*aZ))+(((g-bp)*aZ)+(g*(aY-aZ)));}
float bX(vec3 x,vec3 ac,float n,float bG,float m){float bt=bG-dot(ac,ac);float d=1e30;if(bt>=0.){float i=dot(x,x)-bG;float q=n+(((n>=0.)?1.:(-1.))*sqrt(bt));float aL=0.;if(q!=0.){aL=i/q;}else{aL=0.;}float b0=aL;float b1=q;float bE=min(b0,b1);float bw=max(b0,b1);float aM=0.;if(bE>m){aM=bE;}else{aM=(bw>m)?bw:1e30;}d=aM;}return d;}
float bM(h b,vec4 k,float m){vec3 x=b.C-k.xyz;float n=-dot(x,b.g);return bX(x,dr(x,b.g,n),n,k.w*k.w,m);}
bool af(float d,float bo,float R){return d<(bo-(3.8146973e-6*max(bo,R)));}
void a2(inout G c,float d,vec3 A,int y,vec2 w,vec3 F){c.d=d;c.A=A;c.y=y;c.w=w;c.F=F;c.V=0.;}
void bU(inout G c,h b,float d,vec4 k,int y){a2(c,d,((b.C+(b.g*d))-k.xyz)/vec3(k.w),y,vec2(-1.),vec3(0.));c.V=k.w;}
int du(int a){return cc[a];}
vec4 dj(int a){return cd[a];}
vec4 dl(int a){return ce[a];}
vec4 dm(int a){return cf[a];}
vec4 dv(vec3 cu,float cW){return vec4(cu,cW);}
vec4 bT(int a){vec4 bn=dj(a);vec4 N=dl(a);vec4 j=dm(a);float bl=(N.w*u_time)+j.w;return dv((bn.xyz+(N.xyz*cos(bl)))+(j.xyz*sin(bl)),bn.w);}
int dk(int a){return cg[a];}
vec3 bJ(int a){return ci[a];}
vec4 bI(int a){return ch[a];}
float db(h b,vec4 aX,float m){float bq=dot(aX.xyz,b.g);float d=1e30;if(abs(bq)>1e-12){float b8=(aX.w-dot(aX.xyz,b.C))/bq;d=(b8>m)?b8:1e30;}return d;}
float bL(h b,vec4 Y,vec3 A,float m){float d=db(b,vec4(A,dot(A,Y.xyz)),m);if(d<1e30){vec3 q=(b.C-Y.xyz)+(b.g*d);d=(dot(q,q)<=(Y.w*Y.w))?d:1e30;}return d;}
int c4(int a){return cj[a];}
mat3 bY(int a){return ck[a];}
vec3 ag(vec3 j,int L){vec3 am=vec3(0.);if(L==0){am=j.yzx;}else{vec3 an=vec3(0.);if(L==1){an=j.zxy;}else{an=j;}am=an;}return am;}
float a0(vec2 p,vec2 q){bool ba=p.x>q.x;bool ap=false;if(!ba){bool bb=p.x==q.x;bool ao=false;if(bb){ao=p.y>q.y;}else{ao=bb;}ap=ao;}else{ap=ba;}bool a4=ap;vec2 bB=a4?q:p;vec2 bz=a4?p:q;float bv=(bB.x*bz.y)-(bB.y*bz.x);float aq=0.;if(a4){aq=-bv;}else{aq=bv;}return aq;}
float bO(h b,vec3 dC,vec3 cv,vec3 cw,float m){vec3 P=abs(b.g);int ar=0;if(P.x>P.y){ar=(P.x>P.z)?0:2;}else{ar=(P.y>P.z)?1:2;}int L=ar;vec3 t=ag(b.g,L);vec3 I=ag(dC-b.C,L);vec3 n=I+ag(cv,L);vec3 i=I+ag(cw,L);if(t.z<0.){t=t.yxz;I=I.yxz;n=n.yxz;i=i.yxz;}float a5=t.x/t.z;float a6=t.y/t.z;float dB=1./t.z;vec2 bj=I.xy-(vec2(a5,a6)*I.z);vec2 bm=n.xy-(vec2(a5,a6)*n.z);vec2 J=i.xy-(vec2(a5,a6)*i.z);float N=a0(J,bm);float j=a0(bj,J);float al=a0(bm,bj);float d=1e30;bool bc=((N<0.)||(j<0.))||(al<0.);bool as=false;
if(bc){as=((N>0.)||(j>0.))||(al>0.);}else{as=bc;}bool cE=as;float br=(N+j)+al;if((!cE)&&(br!=0.)){float b9=((((N*I.z)+(j*n.z))+(al*i.z))*dB)/br;d=(b9>m)?b9:1e30;}return d;}
int dy(int a){return cl[a];}
vec2 bH(vec3 t){return vec2(.5+(atan(t.z,t.x)/6.2831855),acos(clamp(t.y,-1.,1.))/3.1415927);}
vec3 dw(vec3 f){vec3 d=vec3(-f.z,0.,f.x);float bA=dot(d,d);vec3 aw=vec3(0.);if(bA>1e-12){aw=d*inversesqrt(bA);}else{aw=vec3(1.,0.,0.);}return aw;}
void c6(inout G c){if(all(equal(c.F,vec3(0.)))){c.w=bH(c.A);c.F=dw(c.A);}}
G c5(h b){G c=dn();float m=0.;vec3 aN=abs(b.C);float R=max(aN.x,max(aN.y,aN.z));int a3=-1;for(int a=0;a<8;a++){vec4 k=bW(a);float d=bM(b,k,m);if(af(d,c.d,R)){bU(c,b,d,k,0);a3=a;}}if(a3>=0){c.y=du(a3);}for(int v=0;v<2;v++){vec4 bZ=bT(v);float b2=bM(b,bZ,m);if(af(b2,c.d,R)){bU(c,b,b2,bZ,dk(v));}}for(int o=0;o<1;o++){vec3 f=bJ(o);float b3=bL(b,bI(o),f,m);if(af(b3,c.d,R)){a2(c,b3,f,c4(o),vec2(0.),vec3(1.,0.,0.));}}int a8=-1;for(int H=0;H<2;H++){mat3 D=bY(H);float b4=bO(b,D[0],D[1],D[2],m);if(af(b4,c.d,R)){
a2(c,b4,normalize(cross(D[1],D[2])),0,vec2(0.),normalize(D[1]));a8=H;}}if(a8>=0){c.y=dy(a8);}c6(c);return c;}
bool a1(int cC){return cC!=0;}
vec4 da(int a){return cq[a];}
vec4 c9(int a){return cr[a];}
vec3 c8(h b,float cB){vec3 by=vec3(0.);for(int a=0;a<1;a++){vec4 k=da(a);vec4 s=c9(a);vec3 b5=k.xyz-b.C;float a7=dot(b5,b.g);bool be=a7>0.;bool aD=false;if(be){aD=a7<(cB+k.w);}else{aD=be;}if(aD){vec3 ac=b5-(b.g*a7);float t=max(length(ac)-k.w,0.);float a9=clamp(1.-(t/s.w),0.,1.);by+=(s.xyz*((a9*a9)*a9));}}return by;}
vec3 ds(vec2 w){return texture(t_sky,w).xyz;}
vec3 c2(vec3 g){return ds(bH(g));}
bool ae(int l){return(l>=0)&&(l<11);}
vec4 df(int a){return cm[a];}
vec4 bS(int a){return cn[a];}
vec4 bR(int a){return co[a];}
vec4 bQ(int a){return cp[a];}
O dg(int l){O e=O(vec3(0.),0.,0.,1.,-1,-1);if(ae(l)){vec4 r=df(l);vec4 ai=bS(l);int aU=l;int aV=l;e=O(r.xyz,r.w,ai.x,ai.y,int(bR(aU).w),int(bQ(aV).w));}return e;}
vec3 bV(int ah,vec2 w){vec3 i=vec3(1.);if(ah==0){i=texture(t_earth,w).xyz;}if(ah==1){i=texture(t_earth_normal,w).xyz;}if(ah==2){i=texture(t_moon,w).xyz;}if(ah==3){i=texture(t_moon_normal,w).xyz;}return i;}
vec3 c1(vec3 f,vec3 F,vec3 cx){vec3 e=normalize((cx*2.)-vec3(1.));vec3 d=normalize(F-(f*dot(f,F)));vec3 n=cross(d,f);return normalize(((d*e.x)+(n*e.y))+(f*e.z));}
float dq(vec3 p,vec3 cz,float V){vec3 e=max(abs(p),abs(cz));return max(1e-30,3.8146973e-6*max(max(e.x,max(e.y,e.z)),V));}
vec3 de(int a){vec3 j=vec3(0.);if(a==0){j=vec3(10.,12.,-2.);}if(a==1){j=vec3(-10.,9.,-6.);}if(a==2){j=vec3(-30.,22.,-72.);}return j;}
float bN(h b,vec4 k,float m){vec3 x=b.C-k.xyz;float n=-dot(x,b.g);return bX(x,x+(b.g*n),n,k.w*k.w,m);}
bool dp(h b,float aa){bool u=false;for(int a=0;a<7;a++){bool ax=false;if(!u){int M=a;h cF=b;vec4 cK=bW(M);float aU=0.;ax=bN(cF,cK,aU)<aa;}else{ax=u;}u=ax;}for(int v=0;v<2;v++){bool ay=false;if(!u){int aV=v;h cQ=b;vec4 cR=bT(aV);float cS=0.;ay=bN(cQ,cR,cS)<aa;}else{ay=u;}u=ay;}for(int o=0;o<1;o++){bool az=false;if(!u){int cT=o;int cU=o;h cG=b;vec4 cH=bI(cT);vec3 cI=bJ(cU);float cJ=0.;az=bL(cG,cH,cI,cJ)<aa;}else{az=u;}u=az;}for(int H=0;H<2;H++){mat3 D=bY(H);bool aA=false;if(!u){aA=bO(b,D[0],D[1],D[2],0.)<aa;
}else{aA=u;}u=aA;}return u;}
vec3 dd(int a){vec3 j=vec3(0.);if(a==0){j=vec3(.75);}if(a==1){j=vec3(.35,.3,.25);}if(a==2){j=vec3(.45,.4,.3);}return j;}
vec3 dt(vec3 g,vec3 p,vec3 f,vec3 cs,O e,vec3 r){if(e.K==4.){return r;}bvec3 aB=bvec3(e.K==0.);vec3 bs=vec3(aB.x?r.x:vec3(0.).x,aB.y?r.y:vec3(0.).y,aB.z?r.z:vec3(0.).z);vec3 s=vec3(.12,.12,.14)*bs;for(int a=0;a<3;a++){vec3 b6=de(a)-p;float bu=length(b6);vec3 aS=b6/vec3(bu);float bD=dot(f,aS);if(bD>0.){float ca=1.;bool bd=a1(cfg_shadows);bool aC=false;if(bd){aC=dp(h(cs,aS),bu);}else{aC=bd;}if(aC){ca=0.;}vec3 cA=normalize(aS-g);float ai=e.dA*pow(max(dot(f,cA),0.),e.dz);s+=((dd(a)*ca)*((bs*bD)+vec3(ai)));
}}return s;}
float dc(int l){int M=l;float at=0.;if(ae(M)){at=bS(l).z;}else{at=1.;}return at;}
vec3 bK(float aQ,vec3 T){float e=clamp(1.-aQ,0.,1.);float bC=e*e;return T+((vec3(1.)-T)*((bC*bC)*e));}
int bP(int Q){int S=1;for(int z=1;z<6;z++){if(z<=Q){S*=2;}}return S;}
vec3 di(int l){int M=l;vec3 au=vec3(0.);if(ae(M)){au=bR(l).xyz;}else{au=vec3(1.);}return au;}
vec3 dh(int l){int M=l;vec3 av=vec3(0.);if(ae(M)){av=bQ(l).xyz;}else{av=vec3(0.);}return av;}
vec3 c7(float aQ,vec3 f,vec3 z){float i=clamp(aQ,0.,1.);float J=i*i;vec3 ab=(f*f)+(z*z);vec3 ak=(f*2.)*i;vec3 cZ=((ab-ak)+vec3(J))/((ab+ak)+vec3(J));vec3 cY=(((ab*J)-ak)+vec3(1.))/(((ab*J)+ak)+vec3(1.));return(cZ+cY)*.5;}
vec3 dx(h cV){vec3 s=vec3(0.);h b=cV;vec3 B=vec3(1.);int Q=1;E aj[4]=E[](E(h(vec3(0.),vec3(0.)),vec3(0.)),E(h(vec3(0.),vec3(0.)),vec3(0.)),E(h(vec3(0.),vec3(0.)),vec3(0.)),E(h(vec3(0.),vec3(0.)),vec3(0.)));for(int a=0;a<4;a++){aj[a]=E(h(vec3(0.),vec3(0.,0.,1.)),vec3(0.));}int W=0;int aW=0;vec3 aE=vec3(0.);float aH=0.;float aI=0.;for(int bh=0;bh<31;bh++){bool bk=false;G c=c5(b);if(a1(cfg_glow)){s+=(B*c8(b,c.d));}if(c.y<0){s+=(B*c2(b.g));}else{O e=dg(c.y);vec3 p=b.C+(b.g*c.d);bool aR=dot(b.g,c.A)<0.;
if(aR){aE=c.A;}else{aE=-c.A;}vec3 f=aE;vec3 r=e.r;if(e.bi>=0){r*=bV(e.bi,c.w);}bool bf=a1(cfg_normal_maps);bool aF=false;if(bf){aF=e.bF>=0;}else{aF=bf;}if(aF){f=c1(f,c.F,bV(e.bF,c.w));}float aT=dq(p,b.C,c.V);s+=(B*dt(b.g,p,f,p+(f*aT),e,r));float aP=clamp(-dot(b.g,f),0.,1.);bool bg=Q<cfg_depth;bool X=false;if(bg){X=e.K!=0.;}else{X=bg;}bool aG=false;if(X){aG=e.K!=4.;}else{aG=X;}if(aG){bk=true;Q++;vec3 cX=reflect(b.g,f);if(e.K==2.){float Z=dc(c.y);if(aR){aH=1./Z;}else{aH=Z;}float cy=aH;vec3 ad=refract(b.g,f,cy);
if(dot(ad,ad)>0.){float T=(Z-1.)/(Z+1.);if(aR){aI=aP;}else{aI=clamp(-dot(normalize(ad),f),0.,1.);}vec3 bx=bK(aI,vec3(T*T));E cD=E(h(p+((-f)*aT),normalize(ad)),(B*(vec3(1.)-bx))*r);for(int v=0;v<4;v++){if(v==W){aj[v]=cD;}}W++;aW+=bP(Q);B*=bx;}}if(e.K==1.){B*=bK(aP,r);}if(e.K==3.){int cL=c.y;int cM=c.y;float cN=aP;vec3 cO=di(cL);vec3 cP=dh(cM);B*=c7(cN,cO,cP);}b=h(p+(f*aT),normalize(cX));}}if(!bk){if(W==0){break;}W--;for(int o=0;o<4;o++){if(o==W){b=aj[o].b;B=aj[o].B;}}int b7=0;for(int z=2;z<6;z++){
int S=bP(z);if(aW>=S){Q=z;b7=S;}}aW-=b7;}}return s;}
vec3 c0(vec3 i){vec3 U=i;if(cfg_color_mode==1){U=i.zxz;}if(cfg_color_mode==2){U=i.zxx;}if(cfg_color_mode==3){U=i.xzz;}if(cfg_color_mode==4){U=i.yyx;}return U;}
void main(){vec3 s=dx(c3(v_ray));if(any(notEqual(s,s))){discard;}frag_color=vec4(c0(clamp(s,vec3(0.),vec3(1.))),1.);}
