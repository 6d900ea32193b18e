<?xml version="1.0" encoding="UTF-8"?>
<xml>
 <!-- written by hexsweep: multipatch NURBS volume -->
 <Geometry type="TensorBSpline3" id="0">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="2">0 0 0 0.5 1 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
0 0 0
0.25 0 0
0.75 0 0
1 0 0
0 1 0
0.25 1 0
0.75 1 0
1 1 0
0 0 1
0.25 0.025000000000000001 1
0.75 0.075000000000000011 1
1 0.10000000000000001 1
0 1 1
0.25 1.0249999999999999 1
0.75 1.075 1
1 1.1000000000000001 1
</coefs>
 </Geometry>
 <Geometry type="TensorNurbs3" id="1">
  <Basis type="TensorNurbsBasis3">
   <Basis type="TensorBSplineBasis3">
    <Basis type="BSplineBasis" index="0">
     <KnotVector degree="2">0 0 0 0.5 1 1 1</KnotVector>
    </Basis>
    <Basis type="BSplineBasis" index="1">
     <KnotVector degree="1">0 0 1 1</KnotVector>
    </Basis>
    <Basis type="BSplineBasis" index="2">
     <KnotVector degree="1">0 0 1 1</KnotVector>
    </Basis>
   </Basis>
   <weights>1 1 1 0.75 1 1 1 1 1 1 1 1 1 1 1 1</weights>
  </Basis>
  <coefs geoDim="3">
1 0.10000000000000001 1
1.25 0.075000000000000011 1
1.75 0.025000000000000001 1
2 0 1
1 0 0
1.25 0 0
1.75 0 0
2 0 0
1 1.1000000000000001 1
1.25 1.075 1
1.75 1.0249999999999999 1
2 1 1
1 1 0
1.25 1 0
1.75 1 0
2 1 0
</coefs>
 </Geometry>
 <MultiPatch parDim="3" id="2">
  <patches type="id_range">0 1</patches>
  <interfaces>
0 2 1 1 0 2 1 1 1 0
</interfaces>
  <boundary>
0 1
0 3
0 4
0 5
0 6
1 2
1 3
1 4
1 5
1 6
</boundary>
 </MultiPatch>
</xml>
