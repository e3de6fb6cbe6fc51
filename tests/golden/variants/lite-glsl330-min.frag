#version 330
struct G{float d;vec3 A;int y;vec2 w;vec3 F;float V;};
struct h{vec3 C;vec3 g;};
struct O{vec3 s;float K;float dE;float dD;int bj;int bI;};
const vec4 cf[8]=vec4[](vec4(0.,-1.4,-12.,1.5),vec4(3.2,-2.,-10.8,1.),vec4(-2.8,-2.,-10.,1.),vec4(1.6,-2.4,-8.4,.6),vec4(-4.5,-2.2,-14.,.8),vec4(-.4,-2.5,-7.8,.5),vec4(-1.8,-2.6,-7.2,.4),vec4(-30.,22.,-72.,5.));
const int cg[8]=int[](1,4,3,6,8,0,10,9);
const vec4 ch[2]=vec4[](vec4(0.,-.8,-12.,.4),vec4(4.8,-1.5,-14.5,.8));
const vec4 ci[2]=vec4[](vec4(2.6,0.,0.,.31415927),vec4(0.,0.,0.,1.5707964));
const vec4 cj[2]=vec4[](vec4(0.,0.,-2.6,0.),vec4(0.,.6,0.,0.));
const int ck[2]=int[](7,5);
const vec4 cl[1]=vec4[](vec4(0.,-3.,-12.,9.));
const vec3 cm[1]=vec3[](vec3(0.,1.,0.));
const int cn[1]=int[](2);
const mat3 co[2]=mat3[](mat3(vec3(-4.5,-3.,-18.),vec3(9.,0.,0.),vec3(9.,5.,0.)),mat3(vec3(-4.5,-3.,-18.),vec3(9.,5.,0.),vec3(0.,5.,0.)));
const int cp[2]=int[](6,6);
const vec4 cq[11]=vec4[](vec4(.15,.3,.85,0.),vec4(1.,1.,1.,0.),vec4(.5,.55,.6,0.),vec4(.96,.98,1.,2.),vec4(1.,1.,1.,3.),vec4(.15,.7,.2,0.),vec4(.9,.9,.92,1.),vec4(1.,1.,1.,0.),vec4(.85,.15,.12,0.),vec4(1.,.92,.65,4.),vec4(.9,.9,.9,0.));
const vec4 cr[11]=vec4[](vec4(.5,30.,1.5,0.),vec4(.25,40.,1.5,0.),vec4(.1,30.,1.5,0.),vec4(.9,80.,1.5,0.),vec4(.8,60.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.6,30.,1.5,0.),vec4(.05,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.),vec4(.5,30.,1.5,0.));
const vec4 cs[11]=vec4[](vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,0.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(.143,.374,1.442,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,2.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.),vec4(1.,1.,1.,-1.));
const vec4 ct[11]=vec4[](vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(3.983,2.385,1.603,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,3.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.),vec4(0.,0.,0.,-1.));
const vec4 cu[1]=vec4[](vec4(-30.,22.,-72.,5.));
const vec4 cv[1]=vec4[](vec4(1.,.65,.25,14.));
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
h c8(vec3 cx){return h(u_eye,normalize(cx));}
G ds(){return G(1e30,vec3(0.,1.,0.),-1,vec2(0.),vec3(1.,0.,0.),0.);}
vec4 b0(int a){return cf[a];}
vec3 dv(vec3 x,vec3 g,float aY){float aP=abs(aY);float aK=0.;if(aP<2048.){aK=1.;}else{float aL=0.;if(aP<32768.){aL=16.;}else{aL=(aP<524288.)?256.:4096.;}aK=aL;}float r=aK;float aZ=floor(aY/r)*r;vec3 bq=floor(g*4096.)*.00024414062;return(x+(bq*aZ))+(((g-bq)*aZ)+(g*(aY-aZ)));}
float b1(vec3 x,vec3 ad,float o,float bJ,float n){float bu=bJ-dot(ad,ad);float d=1e30;if(bu>=0.){float i=dot(x,x)-bJ;float r=o+(((o>=0.)?1.:(-1.))*sqrt(bu));float aM=0.;if(r!=0.){aM=i/r;}else{aM=0.;}float b4=aM;float b5=r;float bH=min(b4,b5);float bx=max(b4,b5);float aN=0.;if(bH>n){aN=bH;}else{aN=(bx>n)?bx:1e30;}d=aN;}return d;}
float bP(h b,vec4 l,float n){vec3 x=b.C-l.xyz;float o=-dot(x,b.g);return b1(x,dv(x,b.g,o),o,l.w*l.w,n);}
bool ag(float d,float bp,float R){return d<(bp-(3.8146973e-6*max(bp,R)));}
void a2(inout G c,float d,vec3 A,int y,vec2 w,vec3 F){c.d=d;c.A=A;c.y=y;c.w=w;c.F=F;c.V=0.;}
void bY(inout G c,h b,float d,vec4 l,int y){a2(c,d,((b.C+(b.g*d))-l.xyz)/vec3(l.w),y,vec2(-1.),vec3(0.));c.V=l.w;}
int dy(int a){return cg[a];}
vec4 dn(int a){return ch[a];}
vec4 dq(int a){return ci[a];}
vec4 dr(int a){return cj[a];}
vec4 dz(vec3 cy,float c1){return vec4(cy,c1);}
vec4 bX(int a){vec4 bo=dn(a);vec4 N=dq(a);vec4 j=dr(a);float bm=(N.w*u_time)+j.w;return dz((bo.xyz+(N.xyz*cos(bm)))+(j.xyz*sin(bm)),bo.w);}
int dp(int a){return ck[a];}
vec3 bM(int a){return cm[a];}
vec4 bL(int a){return cl[a];}
float dg(h b,vec4 aX,float n){float br=dot(aX.xyz,b.g);float d=1e30;if(abs(br)>1e-12){float cd=(aX.w-dot(aX.xyz,b.C))/br;d=(cd>n)?cd:1e30;}return d;}
float bO(h b,vec4 Z,vec3 A,float n){float d=dg(b,vec4(A,dot(A,Z.xyz)),n);if(d<1e30){vec3 r=(b.C-Z.xyz)+(b.g*d);d=(dot(r,r)<=(Z.w*Z.w))?d:1e30;}return d;}
int c9(int a){return cn[a];}
mat3 b2(int a){return co[a];}
vec3 ah(vec3 j,int L){vec3 an=vec3(0.);if(L==0){an=j.yzx;}else{vec3 ao=vec3(0.);if(L==1){ao=j.zxy;}else{ao=j;}an=ao;}return an;}
float a0(vec2 q,vec2 r){bool bb=q.x>r.x;bool aq=false;if(!bb){bool bc=q.x==r.x;bool ap=false;if(bc){ap=q.y>r.y;}else{ap=bc;}aq=ap;}else{aq=bb;}bool a4=aq;vec2 bE=a4?r:q;vec2 bA=a4?q:r;float bw=(bE.x*bA.y)-(bE.y*bA.x);float ar=0.;if(a4){ar=-bw;}else{ar=bw;}return ar;}
float bR(h b,vec3 dG,vec3 cA,vec3 cB,float n){vec3 P=abs(b.g);int as=0;if(P.x>P.y){as=(P.x>P.z)?0:2;}else{as=(P.y>P.z)?1:2;}int L=as;vec3 u=ah(b.g,L);vec3 I=ah(dG-b.C,L);vec3 o=I+ah(cA,L);vec3 i=I+ah(cB,L);if(u.z<0.){u=u.yxz;I=I.yxz;o=o.yxz;i=i.yxz;}float a5=u.x/u.z;float a6=u.y/u.z;float dF=1./u.z;vec2 bk=I.xy-(vec2(a5,a6)*I.z);vec2 bn=o.xy-(vec2(a5,a6)*o.z);vec2 J=i.xy-(vec2(a5,a6)*i.z);float N=a0(J,bn);float j=a0(bk,J);float am=a0(bn,bk);float d=1e30;bool bd=((N<0.)||(j<0.))||(am<0.);bool at=false;
if(bd){at=((N>0.)||(j>0.))||(am>0.);}else{at=bd;}bool cJ=at;float bs=(N+j)+am;if((!cJ)&&(bs!=0.)){float ce=((((N*I.z)+(j*o.z))+(am*i.z))*dF)/bs;d=(ce>n)?ce:1e30;}return d;}
int dC(int a){return cp[a];}
vec2 bK(vec3 u){return vec2(.5+(atan(u.z,u.x)/6.2831855),acos(clamp(u.y,-1.,1.))/3.1415927);}
vec3 dA(vec3 f){vec3 d=vec3(-f.z,0.,f.x);float bD=dot(d,d);vec3 ax=vec3(0.);if(bD>1e-12){ax=d*inversesqrt(bD);}else{ax=vec3(1.,0.,0.);}return ax;}
void db(inout G c){if(all(equal(c.F,vec3(0.)))){c.w=bK(c.A);c.F=dA(c.A);}}
G da(h b){G c=ds();float n=0.;vec3 aO=abs(b.C);float R=max(aO.x,max(aO.y,aO.z));int a3=-1;for(int a=0;a<8;a++){vec4 l=b0(a);float d=bP(b,l,n);if(ag(d,c.d,R)){bY(c,b,d,l,0);a3=a;}}if(a3>=0){c.y=dy(a3);}for(int k=0;k<2;k++){vec4 b3=bX(k);float b6=bP(b,b3,n);if(ag(b6,c.d,R)){bY(c,b,b6,b3,dp(k));}}for(int p=0;p<1;p++){vec3 f=bM(p);float b7=bO(b,bL(p),f,n);if(ag(b7,c.d,R)){a2(c,b7,f,c9(p),vec2(0.),vec3(1.,0.,0.));}}int a8=-1;for(int H=0;H<2;H++){mat3 D=b2(H);float b8=bR(b,D[0],D[1],D[2],n);if(ag(b8,c.d,R)){
a2(c,b8,normalize(cross(D[1],D[2])),0,vec2(0.),normalize(D[1]));a8=H;}}if(a8>=0){c.y=dC(a8);}db(c);return c;}
bool a1(int cH){return cH!=0;}
vec4 df(int a){return cu[a];}
vec4 de(int a){return cv[a];}
vec3 dd(h b,float cG){vec3 bz=vec3(0.);for(int a=0;a<1;a++){vec4 l=df(a);vec4 t=de(a);vec3 b9=l.xyz-b.C;float a7=dot(b9,b.g);bool bf=a7>0.;bool aE=false;if(bf){aE=a7<(cG+l.w);}else{aE=bf;}if(aE){vec3 ad=b9-(b.g*a7);float u=max(length(ad)-l.w,0.);float ba=clamp(1.-(u/t.w),0.,1.);bz+=(t.xyz*((ba*ba)*ba));}}return bz;}
vec3 dw(vec2 w){return texture(t_sky,w).xyz;}
vec3 c7(vec3 g){return dw(bK(g));}
bool af(int m){return(m>=0)&&(m<11);}
vec4 dj(int a){return cq[a];}
vec4 bW(int a){return cr[a];}
vec4 bV(int a){return cs[a];}
vec4 bU(int a){return ct[a];}
O dk(int m){O e=O(vec3(0.),0.,0.,1.,-1,-1);if(af(m)){vec4 s=dj(m);vec4 aj=bW(m);int aU=m;int aV=m;e=O(s.xyz,s.w,aj.x,aj.y,int(bV(aU).w),int(bU(aV).w));}return e;}
vec3 bZ(int ai,vec2 w){vec3 i=vec3(1.);if(ai==0){i=texture(t_earth,w).xyz;}if(ai==1){i=texture(t_earth_normal,w).xyz;}if(ai==2){i=texture(t_moon,w).xyz;}if(ai==3){i=texture(t_moon_normal,w).xyz;}return i;}
vec3 c6(vec3 f,vec3 F,vec3 cC){vec3 e=normalize((cC*2.)-vec3(1.));vec3 d=normalize(F-(f*dot(f,F)));vec3 o=cross(d,f);return normalize(((d*e.x)+(o*e.y))+(f*e.z));}
float du(vec3 q,vec3 cE,float V){vec3 e=max(abs(q),abs(cE));return max(1e-30,3.8146973e-6*max(max(e.x,max(e.y,e.z)),V));}
vec3 bT(int a){vec3 j=vec3(0.);if(a==0){j=vec3(10.,12.,-2.);}if(a==1){j=vec3(-10.,9.,-6.);}if(a==2){j=vec3(-30.,22.,-72.);}return j;}
float bQ(h b,vec4 l,float n){vec3 x=b.C-l.xyz;float o=-dot(x,b.g);return b1(x,x+(b.g*o),o,l.w*l.w,n);}
bool dt(h b,float ab){bool v=false;for(int a=0;a<7;a++){bool ay=false;if(!v){int M=a;h cK=b;vec4 cP=b0(M);float aU=0.;ay=bQ(cK,cP,aU)<ab;}else{ay=v;}v=ay;}for(int k=0;k<2;k++){bool az=false;if(!v){int aV=k;h cV=b;vec4 cW=bX(aV);float cX=0.;az=bQ(cV,cW,cX)<ab;}else{az=v;}v=az;}for(int p=0;p<1;p++){bool aA=false;if(!v){int cY=p;int cZ=p;h cL=b;vec4 cM=bL(cY);vec3 cN=bM(cZ);float cO=0.;aA=bO(cL,cM,cN,cO)<ab;}else{aA=v;}v=aA;}for(int H=0;H<2;H++){mat3 D=b2(H);bool aB=false;if(!v){aB=bR(b,D[0],D[1],D[2],0.)<ab;
}else{aB=v;}v=aB;}return v;}
vec3 di(int a){vec3 j=vec3(0.);if(a==0){j=vec3(.75);}if(a==1){j=vec3(.35,.3,.25);}if(a==2){j=vec3(.45,.4,.3);}return j;}
vec3 dx(vec3 g,vec3 q,vec3 f,vec3 cw,O e,vec3 s){if(e.K==4.){return s;}float a9[3]=float[](0.,0.,0.);for(int a=0;a<3;a++){a9[a]=1.;vec3 ca=bT(a)-q;float bv=length(ca);vec3 bB=ca/vec3(bv);bool be=dot(f,bB)>0.;bool X=false;if(be){X=a1(cfg_shadows);}else{X=be;}bool aC=false;if(X){aC=dt(h(cw,bB),bv);}else{aC=X;}if(aC){a9[a]=0.;}}bvec3 aD=bvec3(e.K==0.);vec3 bt=vec3(aD.x?s.x:vec3(0.).x,aD.y?s.y:vec3(0.).y,aD.z?s.z:vec3(0.).z);vec3 t=vec3(.12,.12,.14)*bt;for(int k=0;k<3;k++){vec3 cb=bT(k)-q;float cz=length(cb);
vec3 bC=cb/vec3(cz);float bG=dot(f,bC);if(bG>0.){vec3 cF=normalize(bC-g);float aj=e.dE*pow(max(dot(f,cF),0.),e.dD);t+=((di(k)*a9[k])*((bt*bG)+vec3(aj)));}}return t;}
float dh(int m){int M=m;float au=0.;if(af(M)){au=bW(m).z;}else{au=1.;}return au;}
vec3 bN(float aR,vec3 T){float e=clamp(1.-aR,0.,1.);float bF=e*e;return T+((vec3(1.)-T)*((bF*bF)*e));}
int bS(int Q){int S=1;for(int z=1;z<6;z++){if(z<=Q){S*=2;}}return S;}
vec3 dm(int m){int M=m;vec3 av=vec3(0.);if(af(M)){av=bV(m).xyz;}else{av=vec3(1.);}return av;}
vec3 dl(int m){int M=m;vec3 aw=vec3(0.);if(af(M)){aw=bU(m).xyz;}else{aw=vec3(0.);}return aw;}
vec3 dc(float aR,vec3 f,vec3 z){float i=clamp(aR,0.,1.);float J=i*i;vec3 ac=(f*f)+(z*z);vec3 al=(f*2.)*i;vec3 c4=((ac-al)+vec3(J))/((ac+al)+vec3(J));vec3 c3=(((ac*J)-al)+vec3(1.))/(((ac*J)+al)+vec3(1.));return(c4+c3)*.5;}
vec3 dB(h c0){vec3 t=vec3(0.);h b=c0;vec3 B=vec3(1.);int Q=1;E ak[4]=E[](E(h(vec3(0.),vec3(0.)),vec3(0.)),E(h(vec3(0.),vec3(0.)),vec3(0.)),E(h(vec3(0.),vec3(0.)),vec3(0.)),E(h(vec3(0.),vec3(0.)),vec3(0.)));for(int a=0;a<4;a++){ak[a]=E(h(vec3(0.),vec3(0.,0.,1.)),vec3(0.));}int W=0;int aW=0;vec3 aF=vec3(0.);float aI=0.;float aJ=0.;for(int bi=0;bi<31;bi++){bool bl=false;G c=da(b);if(a1(cfg_glow)){t+=(B*dd(b,c.d));}if(c.y<0){t+=(B*c7(b.g));}else{O e=dk(c.y);vec3 q=b.C+(b.g*c.d);bool aS=dot(b.g,c.A)<0.;
if(aS){aF=c.A;}else{aF=-c.A;}vec3 f=aF;vec3 s=e.s;if(e.bj>=0){s*=bZ(e.bj,c.w);}bool bg=a1(cfg_normal_maps);bool aG=false;if(bg){aG=e.bI>=0;}else{aG=bg;}if(aG){f=c6(f,c.F,bZ(e.bI,c.w));}float aT=du(q,b.C,c.V);t+=(B*dx(b.g,q,f,q+(f*aT),e,s));float aQ=clamp(-dot(b.g,f),0.,1.);bool bh=Q<cfg_depth;bool Y=false;if(bh){Y=e.K!=0.;}else{Y=bh;}bool aH=false;if(Y){aH=e.K!=4.;}else{aH=Y;}if(aH){bl=true;Q++;vec3 c2=reflect(b.g,f);if(e.K==2.){float aa=dh(c.y);if(aS){aI=1./aa;}else{aI=aa;}float cD=aI;vec3 ae=refract(b.g,f,cD);
if(dot(ae,ae)>0.){float T=(aa-1.)/(aa+1.);if(aS){aJ=aQ;}else{aJ=clamp(-dot(normalize(ae),f),0.,1.);}vec3 by=bN(aJ,vec3(T*T));E cI=E(h(q+((-f)*aT),normalize(ae)),(B*(vec3(1.)-by))*s);for(int k=0;k<4;k++){if(k==W){ak[k]=cI;}}W++;aW+=bS(Q);B*=by;}}if(e.K==1.){B*=bN(aQ,s);}if(e.K==3.){int cQ=c.y;int cR=c.y;float cS=aQ;vec3 cT=dm(cQ);vec3 cU=dl(cR);B*=dc(cS,cT,cU);}b=h(q+(f*aT),normalize(c2));}}if(!bl){if(W==0){break;}W--;for(int p=0;p<4;p++){if(p==W){b=ak[p].b;B=ak[p].B;}}int cc=0;for(int z=2;z<6;z++){
int S=bS(z);if(aW>=S){Q=z;cc=S;}}aW-=cc;}}return t;}
vec3 c5(vec3 i){vec3 U=i;if(cfg_color_mode==1){U=i.zxz;}if(cfg_color_mode==2){U=i.zxx;}if(cfg_color_mode==3){U=i.xzz;}if(cfg_color_mode==4){U=i.yyx;}return U;}
void main(){vec3 t=dB(c8(v_ray));if(any(notEqual(t,t))){discard;}frag_color=vec4(c5(clamp(t,vec3(0.),vec3(1.))),1.);}
