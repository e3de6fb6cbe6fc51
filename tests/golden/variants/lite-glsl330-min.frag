#version 330
struct F{float d;vec3 z;int C;vec2 w;vec3 E;float D;};
struct g{vec3 y;vec3 h;};
struct N{vec3 q;float K;float de;float dd;float Z;vec3 f;vec3 J;int a9;int bw;};
const vec4 bX[8]=vec4[](vec4(0.,-1.4,-12.,1.5),vec4(3.2,-2.,-10.8,1.),vec4(-2.8,-2.,-10.,1.),vec4(1.6,-2.4,-8.4,.6),vec4(-4.5,-2.2,-14.,.8),vec4(-.4,-2.5,-7.8,.5),vec4(-1.8,-2.6,-7.2,.4),vec4(-30.,22.,-72.,5.));
const int bY[8]=int[](1,4,3,6,8,0,10,9);
const vec4 bZ[2]=vec4[](vec4(0.,-.8,-12.,.4),vec4(4.8,-1.5,-14.5,.8));
const vec4 b0[2]=vec4[](vec4(2.6,0.,0.,.31415927),vec4(0.,0.,0.,1.5707964));
const vec4 b1[2]=vec4[](vec4(0.,0.,-2.6,0.),vec4(0.,.6,0.,0.));
const int b2[2]=int[](7,5);
const vec4 b3[1]=vec4[](vec4(0.,-3.,-12.,9.));
const vec3 b4[1]=vec3[](vec3(0.,1.,0.));
const int b5[1]=int[](2);
const mat3 b6[2]=mat3[](mat3(vec3(-4.5,-3.,-18.),vec3(9.,0.,0.),vec3(9.,5.,0.)),mat3(vec3(-4.5,-3.,-18.),vec3(9.,5.,0.),vec3(0.,5.,0.)));
const int b7[2]=int[](6,6);
const vec4 b8[11]=vec4[](vec4(.15,.3,.85,0.),vec4(1.,1.,1.,0.),vec4(.5,.55,.6,0.),vec4(.96,.98,1.,2.),vec4(1.,1.,1.,3.),vec4(.15,.7,.2,0.),vec4(.9,.9,.92,1.),vec4(1.,1.,1.,0.),vec4(.85,.15,.12,0.),vec4(1.,.92,.65,4.),vec4(.9,.9,.9,0.));
const vec4 b9[11]=vec4[](vec4(.5,30.,1.5,0.),vec4(.25,40.,1.5,0.),vec4(.1,30.,1.5,0.),vec4(.9,80.,1.5,0.),vec4(.8,60.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.6,30.,1.5,0.),vec4(.05,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.));
const vec4 ca[11]=vec4[](vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,0.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(.143,.374,1.442,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,2.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.));
const vec4 cb[11]=vec4[](vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(3.983,2.385,1.603,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,3.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.));
const vec4 cc[1]=vec4[](vec4(-30.,22.,-72.,5.));
const vec4 cd[1]=vec4[](vec4(1.,.65,.25,14.));
struct t{g b;vec3 A;int Q;};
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
g cK(vec3 ce){return g(u_eye,normalize(ce));}
F c4(){return F(1e30,vec3(0.,1.,0.),-1,vec2(0.),vec3(1.,0.,0.),0.);}
vec4 bJ(int a){return bX[a];}
vec3 c6(vec3 x,vec3 h,float aO){float aI=abs(aO);float aB=0.;if(aI<2048.){aB=1.;}else{float aC=0.;if(aI<32768.){aC=16.;}else{aC=(aI<524288.)?256.:4096.;}aB=aC;}float p=aB;float aP=floor(aO/p)*p;vec3 bg=floor(h*4096.)*.00024414062;return(x+(bg*aP))+(((h-bg)*aP)+(h*(aO-aP)));}
float bK(vec3 x,vec3 ac,float n,float bx,float m){float bk=bx-dot(ac,ac);float d=1e30;if(bk>=0.){float i=dot(x,x)-bx;float p=n+(((n>=0.)?1.:(-1.))*sqrt(bk));float aD=0.;if(p!=0.){aD=i/p;}else{aD=0.;}float bN=aD;float bO=p;float bv=min(bN,bO);float bn=max(bN,bO);float aE=0.;if(bv>m){aE=bv;}else{aE=(bn>m)?bn:1e30;}d=aE;}return d;}
float bD(g b,vec4 k,float m){vec3 x=b.y-k.xyz;float n=-dot(x,b.h);return bK(x,c6(x,b.h,n),n,k.w*k.w,m);}
bool ae(float d,float bf,float R){return d<(bf-(3.8146973e-6*max(bf,R)));}
void aT(inout F c,float d,vec3 z,int C,vec2 w,vec3 E){c.d=d;c.z=z;c.C=C;c.w=w;c.E=E;c.D=0.;}
void bH(inout F c,g b,float d,vec4 k,int C){aT(c,d,((b.y+(b.h*d))-k.xyz)/vec3(k.w),C,vec2(-1.),vec3(0.));c.D=k.w;}
int c9(int a){return bY[a];}
vec4 c0(int a){return bZ[a];}
vec4 c2(int a){return b0[a];}
vec4 c3(int a){return b1[a];}
vec4 bG(int a){vec4 be=c0(a);vec4 M=c2(a);vec4 j=c3(a);float bc=(M.w*u_time)+j.w;return vec4((be.xyz+(M.xyz*cos(bc)))+(j.xyz*sin(bc)),be.w);}
int c1(int a){return b2[a];}
vec3 bA(int a){return b4[a];}
vec4 bz(int a){return b3[a];}
float cS(g b,vec4 aN,float m){float bh=dot(aN.xyz,b.h);float d=1e30;if(abs(bh)>1e-12){float bU=(aN.w-dot(aN.xyz,b.y))/bh;d=(bU>m)?bU:1e30;}return d;}
float bC(g b,vec4 Y,vec3 z,float m){float d=cS(b,vec4(z,dot(z,Y.xyz)),m);if(d<1e30){vec3 p=(b.y-Y.xyz)+(b.h*d);d=(dot(p,p)<=(Y.w*Y.w))?d:1e30;}return d;}
int cL(int a){return b5[a];}
mat3 bL(int a){return b6[a];}
vec3 af(vec3 j,int L){vec3 aF=vec3(0.);if(L==0){aF=j.yzx;}else{vec3 aG=vec3(0.);if(L==1){aG=j.zxy;}else{aG=j;}aF=aG;}return aF;}
float aQ(vec2 o,vec2 p){bool a1=o.x>p.x;bool ak=false;if(!a1){bool a2=o.x==p.x;bool aj=false;if(a2){aj=o.y>p.y;}else{aj=a2;}ak=aj;}else{ak=a1;}bool aV=ak;vec2 bs=aV?p:o;vec2 bq=aV?o:p;float bm=(bs.x*bq.y)-(bs.y*bq.x);float al=0.;if(aV){al=-bm;}else{al=bm;}return al;}
float bF(g b,vec3 dg,vec3 cf,vec3 cg,float m){vec3 O=abs(b.h);int am=0;if(O.x>O.y){am=(O.x>O.z)?0:2;}else{am=(O.y>O.z)?1:2;}int L=am;vec3 s=af(b.h,L);vec3 H=af(dg-b.y,L);vec3 n=H+af(cf,L);vec3 i=H+af(cg,L);if(s.z<0.){s=s.yxz;H=H.yxz;n=n.yxz;i=i.yxz;}float aW=s.x/s.z;float aX=s.y/s.z;float df=1./s.z;vec2 ba=H.xy-(vec2(aW,aX)*H.z);vec2 bd=n.xy-(vec2(aW,aX)*n.z);vec2 I=i.xy-(vec2(aW,aX)*i.z);float M=aQ(I,bd);float j=aQ(ba,I);float ai=aQ(bd,ba);float d=1e30;bool a3=((M<0.)||(j<0.))||(ai<0.);bool an=false;
if(a3){an=((M>0.)||(j>0.))||(ai>0.);}else{an=a3;}bool co=an;float bi=(M+j)+ai;if((!co)&&(bi!=0.)){float bV=((((M*H.z)+(j*n.z))+(ai*i.z))*df)/bi;d=(bV>m)?bV:1e30;}return d;}
int dc(int a){return b7[a];}
vec2 by(vec3 s){return vec2(.5+(atan(s.z,s.x)/6.2831855),acos(clamp(s.y,-1.,1.))/3.1415927);}
vec3 da(vec3 f){vec3 d=vec3(-f.z,0.,f.x);float br=dot(d,d);vec3 ao=vec3(0.);if(br>1e-12){ao=d*inversesqrt(br);}else{ao=vec3(1.,0.,0.);}return ao;}
void cN(inout F c){if(all(equal(c.E,vec3(0.)))){c.w=by(c.z);c.E=da(c.z);}}
F cM(g b){F c=c4();float m=0.;vec3 aH=abs(b.y);float R=max(aH.x,max(aH.y,aH.z));int aU=-1;for(int a=0;a<8;a++){vec4 k=bJ(a);float d=bD(b,k,m);if(ae(d,c.d,R)){bH(c,b,d,k,0);aU=a;}}if(aU>=0){c.C=c9(aU);}for(int v=0;v<2;v++){vec4 bM=bG(v);float bP=bD(b,bM,m);if(ae(bP,c.d,R)){bH(c,b,bP,bM,c1(v));}}for(int l=0;l<1;l++){vec3 f=bA(l);float bQ=bC(b,bz(l),f,m);if(ae(bQ,c.d,R)){aT(c,bQ,f,cL(l),vec2(0.),vec3(1.,0.,0.));}}int aZ=-1;for(int G=0;G<2;G++){mat3 B=bL(G);float bR=bF(b,B[0],B[1],B[2],m);if(ae(bR,c.d,R)){
aT(c,bR,normalize(cross(B[1],B[2])),0,vec2(0.),normalize(B[1]));aZ=G;}}if(aZ>=0){c.C=dc(aZ);}cN(c);return c;}
bool aS(int cm){return cm!=0;}
vec4 cR(int a){return cc[a];}
vec4 cQ(int a){return cd[a];}
vec3 cP(g b,float cl){vec3 bp=vec3(0.);for(int a=0;a<1;a++){vec4 k=cR(a);vec4 r=cQ(a);vec3 bS=k.xyz-b.y;float aY=dot(bS,b.h);bool a5=aY>0.;bool av=false;if(a5){av=aY<(cl+k.w);}else{av=a5;}if(av){vec3 ac=bS-(b.h*aY);float s=max(length(ac)-k.w,0.);float a0=clamp(1.-(s/r.w),0.,1.);bp+=(r.xyz*((a0*a0)*a0));}}return bp;}
vec3 c7(vec2 w){return texture(t_sky,w).xyz;}
vec3 cJ(vec3 h){return c7(by(h));}
vec4 cV(int a){return b8[a];}
vec4 cY(int a){return b9[a];}
vec4 cX(int a){return ca[a];}
vec4 cW(int a){return cb[a];}
N cZ(int P){N e=N(vec3(0.),0.,0.,1.,1.,vec3(1.),vec3(0.),-1,-1);if((P>=0)&&(P<11)){vec4 q=cV(P);vec4 U=cY(P);vec4 f=cX(P);vec4 J=cW(P);e=N(q.xyz,q.w,U.x,U.y,U.z,f.xyz,J.xyz,int(f.w),int(J.w));}return e;}
vec3 bI(int ag,vec2 w){vec3 i=vec3(1.);if(ag==0){i=texture(t_earth,w).xyz;}if(ag==1){i=texture(t_earth_normal,w).xyz;}if(ag==2){i=texture(t_moon,w).xyz;}if(ag==3){i=texture(t_moon_normal,w).xyz;}return i;}
vec3 cI(vec3 f,vec3 E,vec3 ch){vec3 e=normalize((ch*2.)-vec3(1.));vec3 d=normalize(E-(f*dot(f,E)));vec3 n=cross(d,f);return normalize(((d*e.x)+(n*e.y))+(f*e.z));}
vec3 cU(int a){vec3 j=vec3(0.);if(a==0){j=vec3(10.,12.,-2.);}if(a==1){j=vec3(-10.,9.,-6.);}if(a==2){j=vec3(-30.,22.,-72.);}return j;}
vec3 aR(vec3 o,vec3 f,vec3 cj,float D){vec3 e=max(abs(o),abs(cj));return o+(f*max(1e-30,3.8146973e-6*max(max(e.x,max(e.y,e.z)),D)));}
float bE(g b,vec4 k,float m){vec3 x=b.y-k.xyz;float n=-dot(x,b.h);return bK(x,x+(b.h*n),n,k.w*k.w,m);}
bool c5(g b,float aa){bool u=false;for(int a=0;a<7;a++){bool ap=false;if(!u){int cp=a;g cq=b;vec4 cv=bJ(cp);float cw=0.;ap=bE(cq,cv,cw)<aa;}else{ap=u;}u=ap;}for(int v=0;v<2;v++){bool aq=false;if(!u){int cx=v;g cy=b;vec4 cz=bG(cx);float cA=0.;aq=bE(cy,cz,cA)<aa;}else{aq=u;}u=aq;}for(int l=0;l<1;l++){bool ar=false;if(!u){int cB=l;int cC=l;g cr=b;vec4 cs=bz(cB);vec3 ct=bA(cC);float cu=0.;ar=bC(cr,cs,ct,cu)<aa;}else{ar=u;}u=ar;}for(int G=0;G<2;G++){mat3 B=bL(G);bool as=false;if(!u){as=bF(b,B[0],B[1],B[2],0.)<aa;
}else{as=u;}u=as;}return u;}
vec3 cT(int a){vec3 j=vec3(0.);if(a==0){j=vec3(.75);}if(a==1){j=vec3(.35,.3,.25);}if(a==2){j=vec3(.45,.4,.3);}return j;}
vec3 c8(g b,vec3 o,vec3 f,float D,N e,vec3 q){if(e.K==4.){return q;}bvec3 at=bvec3(e.K==0.);vec3 bj=vec3(at.x?q.x:vec3(0.).x,at.y?q.y:vec3(0.).y,at.z?q.z:vec3(0.).z);vec3 r=vec3(.12,.12,.14)*bj;for(int a=0;a<3;a++){vec3 bT=cU(a)-o;float bl=length(bT);vec3 aM=bT/vec3(bl);float bu=dot(f,aM);if(bu>0.){float bW=1.;bool a4=aS(cfg_shadows);bool au=false;if(a4){au=c5(g(aR(o,f,b.y,D),aM),bl);}else{au=a4;}if(au){bW=0.;}vec3 ck=normalize(aM-b.h);float U=e.de*pow(max(dot(f,ck),0.),e.dd);r+=((cT(a)*bW)*((bj*bu)+vec3(U)));
}}return r;}
vec3 bB(float aK,vec3 S){float e=clamp(1.-aK,0.,1.);float bt=e*e;return S+((vec3(1.)-S)*((bt*bt)*e));}
vec3 cO(float aK,vec3 f,vec3 J){float i=clamp(aK,0.,1.);float I=i*i;vec3 ab=(f*f)+(J*J);vec3 ah=(f*2.)*i;vec3 cG=((ab-ah)+vec3(I))/((ab+ah)+vec3(I));vec3 cF=(((ab*I)-ah)+vec3(1.))/(((ab*I)+ah)+vec3(1.));return(cG+cF)*.5;}
vec3 db(g cD){vec3 r=vec3(0.);g b=cD;vec3 A=vec3(1.);int Q=1;t V[8]=t[](t(g(vec3(0.),vec3(0.)),vec3(0.),0),t(g(vec3(0.),vec3(0.)),vec3(0.),0),t(g(vec3(0.),vec3(0.)),vec3(0.),0),t(g(vec3(0.),vec3(0.)),vec3(0.),0),t(g(vec3(0.),vec3(0.)),vec3(0.),0),t(g(vec3(0.),vec3(0.)),vec3(0.),0),t(g(vec3(0.),vec3(0.)),vec3(0.),0),t(g(vec3(0.),vec3(0.)),vec3(0.),0));for(int a=0;a<8;a++){V[a]=t(g(vec3(0.),vec3(0.,0.,1.)),vec3(0.),0);}int W=0;vec3 aw=vec3(0.);float az=0.;float aA=0.;for(int a8=0;a8<255;a8++){bool bb=false;
F c=cM(b);if(aS(cfg_glow)){r+=(A*cP(b,c.d));}if(c.C<0){r+=(A*cJ(b.h));}else{N e=cZ(c.C);vec3 o=b.y+(b.h*c.d);bool aL=dot(b.h,c.z)<0.;if(aL){aw=c.z;}else{aw=-c.z;}vec3 f=aw;vec3 q=e.q;if(e.a9>=0){q*=bI(e.a9,c.w);}bool a6=aS(cfg_normal_maps);bool ax=false;if(a6){ax=e.bw>=0;}else{ax=a6;}if(ax){f=cI(f,c.E,bI(e.bw,c.w));}r+=(A*c8(b,o,f,c.D,e,q));float aJ=clamp(-dot(b.h,f),0.,1.);bool a7=Q<cfg_depth;bool X=false;if(a7){X=e.K!=0.;}else{X=a7;}bool ay=false;if(X){ay=e.K!=4.;}else{ay=X;}if(ay){bb=true;Q++;
vec3 cE=reflect(b.h,f);if(e.K==2.){if(aL){az=1./e.Z;}else{az=e.Z;}float ci=az;vec3 ad=refract(b.h,f,ci);if(dot(ad,ad)>0.){float S=(e.Z-1.)/(e.Z+1.);if(aL){aA=aJ;}else{aA=clamp(-dot(normalize(ad),f),0.,1.);}vec3 bo=bB(aA,vec3(S*S));t cn=t(g(aR(o,-f,b.y,c.D),normalize(ad)),(A*(vec3(1.)-bo))*q,Q);for(int v=0;v<8;v++){if(v==W){V[v]=cn;}}W++;A*=bo;}}if(e.K==1.){A*=bB(aJ,q);}if(e.K==3.){A*=cO(aJ,e.f,e.J);}b=g(aR(o,f,b.y,c.D),normalize(cE));}}if(!bb){if(W==0){break;}W--;for(int l=0;l<8;l++){if(l==W){b=V[l].b;
A=V[l].A;Q=V[l].Q;}}}}return r;}
vec3 cH(vec3 i){vec3 T=i;if(cfg_color_mode==1){T=i.zxz;}if(cfg_color_mode==2){T=i.zxx;}if(cfg_color_mode==3){T=i.xzz;}if(cfg_color_mode==4){T=i.yyx;}return T;}
void main(){vec3 r=db(cK(v_ray));if(any(notEqual(r,r))){discard;}frag_color=vec4(cH(clamp(r,vec3(0.),vec3(1.))),1.);}
