# Writes two_rooms_mm.ifc, the hand-written IFC4 fixture of tests/bim (millimetres, two rooms,
# a door, a doorway, a window and a door that fills no opening). Run from this folder.
lines=[]; n=[0]
def e(s):
    n[0]+=1; lines.append(f"#{n[0]}={s};"); return f"#{n[0]}"
gid=[0]
def g():
    gid[0]+=1; return "'" + ("%022d" % gid[0]) + "'"
o=e("IFCCARTESIANPOINT((0.,0.,0.))")
z=e("IFCDIRECTION((0.,0.,1.))"); x=e("IFCDIRECTION((1.,0.,0.))")
world=e(f"IFCAXIS2PLACEMENT3D({o},{z},{x})")
ctx=e(f"IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,1.E-05,{world},$)")
mm=e("IFCSIUNIT(*,.LENGTHUNIT.,.MILLI.,.METRE.)")
units=e(f"IFCUNITASSIGNMENT(({mm}))")
proj=e(f"IFCPROJECT({g()},$,'Two rooms',$,$,$,$,({ctx}),{units})")
bpl=e(f"IFCLOCALPLACEMENT($,{world})")
bld=e(f"IFCBUILDING({g()},$,'Building',$,$,{bpl},$,$,.ELEMENT.,$,$,$)")
e(f"IFCRELAGGREGATES({g()},$,$,$,{proj},({bld}))")
spl=e(f"IFCLOCALPLACEMENT({bpl},{world})")
st=e(f"IFCBUILDINGSTOREY({g()},$,'Ground',$,$,{spl},$,$,.ELEMENT.,0.)")
up_o=e("IFCCARTESIANPOINT((0.,0.,3000.))")
up_a=e(f"IFCAXIS2PLACEMENT3D({up_o},$,$)")
upl=e(f"IFCLOCALPLACEMENT({bpl},{up_a})")
up=e(f"IFCBUILDINGSTOREY({g()},$,'Upper',$,$,{upl},$,$,.ELEMENT.,3000.)")
e(f"IFCRELAGGREGATES({g()},$,$,$,{bld},({st},{up}))")
def box(cx,cy,dx,dy,h,z0=0.):
    c2=e(f"IFCCARTESIANPOINT(({cx},{cy}))")
    a2=e(f"IFCAXIS2PLACEMENT2D({c2},$)")
    prof=e(f"IFCRECTANGLEPROFILEDEF(.AREA.,$,{a2},{dx},{dy})")
    p0=e(f"IFCCARTESIANPOINT((0.,0.,{z0}))")
    a3=e(f"IFCAXIS2PLACEMENT3D({p0},$,$)")
    solid=e(f"IFCEXTRUDEDAREASOLID({prof},{a3},{z},{h})")
    rep=e(f"IFCSHAPEREPRESENTATION({ctx},'Body','SweptSolid',({solid}))")
    return e(f"IFCPRODUCTDEFINITIONSHAPE($,$,({rep}))")
def place(): return e(f"IFCLOCALPLACEMENT({spl},{world})")
contained=[]
def wall(name,*b):
    w=e(f"IFCWALL({g()},$,'{name}',$,$,{place()},{box(*b)},$,.STANDARD.)"); contained.append(w); return w
south=wall('south',3500.,0.,7000.,100.,2700.)
middle=wall('middle',4000.,1500.,100.,3000.,2700.)
north=wall('north',3500.,3000.,7000.,100.,2700.)
def opening(host,name,*b):
    op=e(f"IFCOPENINGELEMENT({g()},$,'{name}',$,$,{place()},{box(*b)},$,.OPENING.)")
    e(f"IFCRELVOIDSELEMENT({g()},$,$,$,{host},{op})"); return op
op1=opening(middle,'door hole',4000.,1500.,300.,900.,2000.)
d1=e(f"IFCDOOR({g()},$,'inner door',$,$,{place()},{box(4000.,1500.,50.,900.,2000.)},$,2000.,900.,.DOOR.,.SINGLE_SWING_LEFT.,$)")
e(f"IFCRELFILLSELEMENT({g()},$,$,$,{op1},{d1})"); contained.append(d1)
opening(south,'doorway',2000.,0.,1000.,300.,2100.)
op3=opening(north,'window hole',2000.,3000.,1200.,300.,1200.,900.)
w1=e(f"IFCWINDOW({g()},$,'window',$,$,{place()},{box(2000.,3000.,1200.,50.,1200.,900.)},$,1200.,1200.,.WINDOW.,.SINGLE_PANEL.,$)")
e(f"IFCRELFILLSELEMENT({g()},$,$,$,{op3},{w1})"); contained.append(w1)
d2=e(f"IFCDOOR({g()},$,'front door',$,$,{place()},{box(5500.,0.,800.,50.,2000.)},$,2000.,800.,.DOOR.,.SINGLE_SWING_LEFT.,$)")
contained.append(d2)
sa=e(f"IFCSPACE({g()},$,'1',$,$,{place()},{box(2000.,1500.,3900.,2900.,2700.)},'Room A',.ELEMENT.,.INTERNAL.,$)")
sb=e(f"IFCSPACE({g()},$,'2',$,$,{place()},{box(5500.,1500.,2900.,2900.,2700.)},'Room B',.ELEMENT.,.INTERNAL.,$)")
e(f"IFCRELAGGREGATES({g()},$,$,$,{st},({sa},{sb}))")
e(f"IFCRELCONTAINEDINSPATIALSTRUCTURE({g()},$,$,$,({','.join(contained)}),{st})")
head="""ISO-10303-21;
HEADER;
FILE_DESCRIPTION(('ViewDefinition [CoordinationView]'),'2;1');
FILE_NAME('two_rooms_mm.ifc','2026-12-17T00:00:00',('Lintel'),('Lintel'),'hand-written test fixture','Lintel','');
FILE_SCHEMA(('IFC4'));
ENDSEC;
DATA;
"""
open('two_rooms_mm.ifc','w').write(head+"\n".join(lines)+"\nENDSEC;\nEND-ISO-10303-21;\n")
