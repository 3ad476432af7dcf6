<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Fanuc AM100iB" guid="{cb3be3d4-df40-45e1-24fa-616ed35dd7d1}" description="Fanuc AM100iB (ARC Mate 100iB) six-axis arc-welding robot: rigid-body dynamics with gear, rotor inertia and friction per axis; driving and friction torques on the motor shafts in; joint and motor kinematics, member and motor loading torques, motor currents, voltages and electrical power (equivalent DC motors), TCP pose and energies out." version="0.1.0" license="MIT" generationTool="fanuc_am100ib 0.1.0 (Rust)" variableNamingConvention="structured" numberOfEventIndicators="12">
  <ModelExchange modelIdentifier="FanucAM100iB" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="FanucAM100iB" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V.s/rad">
      <BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard (always sent)"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error (always sent)"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal (always sent)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (only when named in fmi2SetDebugLogging)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].torque" valueReference="101" description="driving torque on motor shaft 1 as commanded; the drive delivers it within drive[1].peakTorque" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].torque" valueReference="102" description="driving torque on motor shaft 2 as commanded; the drive delivers it within drive[2].peakTorque" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].torque" valueReference="103" description="driving torque on motor shaft 3 as commanded; the drive delivers it within drive[3].peakTorque" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].torque" valueReference="104" description="driving torque on motor shaft 4 as commanded; the drive delivers it within drive[4].peakTorque" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].torque" valueReference="105" description="driving torque on motor shaft 5 as commanded; the drive delivers it within drive[5].peakTorque" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].torque" valueReference="106" description="driving torque on motor shaft 6 as commanded; the drive delivers it within drive[6].peakTorque" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].friction" valueReference="111" description="friction torque on motor shaft 1, added algebraically to the driving torque (give it the sign that opposes the motion)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].friction" valueReference="112" description="friction torque on motor shaft 2, added algebraically to the driving torque (give it the sign that opposes the motion)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].friction" valueReference="113" description="friction torque on motor shaft 3, added algebraically to the driving torque (give it the sign that opposes the motion)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].friction" valueReference="114" description="friction torque on motor shaft 4, added algebraically to the driving torque (give it the sign that opposes the motion)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].friction" valueReference="115" description="friction torque on motor shaft 5, added algebraically to the driving torque (give it the sign that opposes the motion)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].friction" valueReference="116" description="friction torque on motor shaft 6, added algebraically to the driving torque (give it the sign that opposes the motion)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].saturated" valueReference="121" description="true while drive[1].torque is beyond drive[1].peakTorque and drive 1 delivers its peak torque instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at events only, located by the drive's event indicator (indicators 7-12: the margin of drive[1].torque to the side of drive[1].peakTorque it was on at the last event)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].saturated" valueReference="122" description="true while drive[2].torque is beyond drive[2].peakTorque and drive 2 delivers its peak torque instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at events only, located by the drive's event indicator (indicators 7-12: the margin of drive[2].torque to the side of drive[2].peakTorque it was on at the last event)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].saturated" valueReference="123" description="true while drive[3].torque is beyond drive[3].peakTorque and drive 3 delivers its peak torque instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at events only, located by the drive's event indicator (indicators 7-12: the margin of drive[3].torque to the side of drive[3].peakTorque it was on at the last event)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].saturated" valueReference="124" description="true while drive[4].torque is beyond drive[4].peakTorque and drive 4 delivers its peak torque instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at events only, located by the drive's event indicator (indicators 7-12: the margin of drive[4].torque to the side of drive[4].peakTorque it was on at the last event)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].saturated" valueReference="125" description="true while drive[5].torque is beyond drive[5].peakTorque and drive 5 delivers its peak torque instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at events only, located by the drive's event indicator (indicators 7-12: the margin of drive[5].torque to the side of drive[5].peakTorque it was on at the last event)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].saturated" valueReference="126" description="true while drive[6].torque is beyond drive[6].peakTorque and drive 6 delivers its peak torque instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at events only, located by the drive's event indicator (indicators 7-12: the margin of drive[6].torque to the side of drive[6].peakTorque it was on at the last event)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].angle" valueReference="201" description="angle of J1; joint[1].initialAngle at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].angle" valueReference="202" description="angle of J2; joint[2].initialAngle at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].angle" valueReference="203" description="angle of J3 (controller convention: forearm relative to the horizontal; physical J3 axis = J2 + J3); joint[3].initialAngle at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].angle" valueReference="204" description="angle of J4; joint[4].initialAngle at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].angle" valueReference="205" description="angle of J5; joint[5].initialAngle at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].angle" valueReference="206" description="angle of J6; joint[6].initialAngle at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].speed" valueReference="211" description="speed of J1; joint[1].initialSpeed at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="20" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].speed" valueReference="212" description="speed of J2; joint[2].initialSpeed at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="21" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].speed" valueReference="213" description="speed of J3 (controller convention: forearm relative to the horizontal; physical J3 axis = J2 + J3); joint[3].initialSpeed at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="22" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].speed" valueReference="214" description="speed of J4; joint[4].initialSpeed at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="23" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].speed" valueReference="215" description="speed of J5; joint[5].initialSpeed at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="24" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].speed" valueReference="216" description="speed of J6; joint[6].initialSpeed at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="25" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].acceleration" valueReference="221" description="acceleration of J1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="26"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].acceleration" valueReference="222" description="acceleration of J2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="27"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].acceleration" valueReference="223" description="acceleration of J3 (controller convention: forearm relative to the horizontal; physical J3 axis = J2 + J3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].acceleration" valueReference="224" description="acceleration of J4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].acceleration" valueReference="225" description="acceleration of J5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].acceleration" valueReference="226" description="acceleration of J6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="31"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].torque" valueReference="231" description="loading torque of member 1: torque the drive transmits to the arm through physical axis 1, i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].torque" valueReference="232" description="loading torque of member 2: torque the drive transmits to the arm through physical axis 2, i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].torque" valueReference="233" description="loading torque of member 3: torque the drive transmits to the arm through physical axis 3 (physical J3: forearm relative to the upper arm, joint[2] + joint[3] in the controller convention), i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].torque" valueReference="234" description="loading torque of member 4: torque the drive transmits to the arm through physical axis 4, i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].torque" valueReference="235" description="loading torque of member 5: torque the drive transmits to the arm through physical axis 5, i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].torque" valueReference="236" description="loading torque of member 6: torque the drive transmits to the arm through physical axis 6, i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].torque" valueReference="301" description="loading torque of motor shaft 1: joint[1].torque / drive[1].ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].torque" valueReference="302" description="loading torque of motor shaft 2: joint[2].torque / drive[2].ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].torque" valueReference="303" description="loading torque of motor shaft 3: joint[3].torque / drive[3].ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].torque" valueReference="304" description="loading torque of motor shaft 4: joint[4].torque / drive[4].ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].torque" valueReference="305" description="loading torque of motor shaft 5: joint[5].torque / drive[5].ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].torque" valueReference="306" description="loading torque of motor shaft 6: joint[6].torque / drive[6].ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].angle" valueReference="311" description="angle of motor shaft 1: drive[1].ratio times physical joint angle 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].angle" valueReference="312" description="angle of motor shaft 2: drive[2].ratio times physical joint angle 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].angle" valueReference="313" description="angle of motor shaft 3: drive[3].ratio times physical joint angle 3 (physical J3: forearm relative to the upper arm, joint[2] + joint[3] in the controller convention)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].angle" valueReference="314" description="angle of motor shaft 4: drive[4].ratio times physical joint angle 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].angle" valueReference="315" description="angle of motor shaft 5: drive[5].ratio times physical joint angle 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].angle" valueReference="316" description="angle of motor shaft 6: drive[6].ratio times physical joint angle 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].speed" valueReference="321" description="speed of motor shaft 1: drive[1].ratio times physical joint speed 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].speed" valueReference="322" description="speed of motor shaft 2: drive[2].ratio times physical joint speed 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].speed" valueReference="323" description="speed of motor shaft 3: drive[3].ratio times physical joint speed 3 (physical J3: forearm relative to the upper arm, joint[2] + joint[3] in the controller convention)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].speed" valueReference="324" description="speed of motor shaft 4: drive[4].ratio times physical joint speed 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].speed" valueReference="325" description="speed of motor shaft 5: drive[5].ratio times physical joint speed 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].speed" valueReference="326" description="speed of motor shaft 6: drive[6].ratio times physical joint speed 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].power" valueReference="331" description="mechanical power of motor 1: the driving torque delivered (drive[1].torque within drive[1].peakTorque) times motor[1].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].power" valueReference="332" description="mechanical power of motor 2: the driving torque delivered (drive[2].torque within drive[2].peakTorque) times motor[2].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].power" valueReference="333" description="mechanical power of motor 3: the driving torque delivered (drive[3].torque within drive[3].peakTorque) times motor[3].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].power" valueReference="334" description="mechanical power of motor 4: the driving torque delivered (drive[4].torque within drive[4].peakTorque) times motor[4].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].power" valueReference="335" description="mechanical power of motor 5: the driving torque delivered (drive[5].torque within drive[5].peakTorque) times motor[5].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].power" valueReference="336" description="mechanical power of motor 6: the driving torque delivered (drive[6].torque within drive[6].peakTorque) times motor[6].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].current" valueReference="341" description="current of motor 1 (equivalent DC motor): the driving torque delivered (drive[1].torque within drive[1].peakTorque) / motor[1].torqueConstant" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].current" valueReference="342" description="current of motor 2 (equivalent DC motor): the driving torque delivered (drive[2].torque within drive[2].peakTorque) / motor[2].torqueConstant" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].current" valueReference="343" description="current of motor 3 (equivalent DC motor): the driving torque delivered (drive[3].torque within drive[3].peakTorque) / motor[3].torqueConstant" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].current" valueReference="344" description="current of motor 4 (equivalent DC motor): the driving torque delivered (drive[4].torque within drive[4].peakTorque) / motor[4].torqueConstant" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].current" valueReference="345" description="current of motor 5 (equivalent DC motor): the driving torque delivered (drive[5].torque within drive[5].peakTorque) / motor[5].torqueConstant" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].current" valueReference="346" description="current of motor 6 (equivalent DC motor): the driving torque delivered (drive[6].torque within drive[6].peakTorque) / motor[6].torqueConstant" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].voltage" valueReference="351" description="terminal voltage of motor 1 (equivalent DC motor, no inductance): motor[1].resistance * motor[1].current + motor[1].backEmfConstant * motor[1].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].voltage" valueReference="352" description="terminal voltage of motor 2 (equivalent DC motor, no inductance): motor[2].resistance * motor[2].current + motor[2].backEmfConstant * motor[2].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].voltage" valueReference="353" description="terminal voltage of motor 3 (equivalent DC motor, no inductance): motor[3].resistance * motor[3].current + motor[3].backEmfConstant * motor[3].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].voltage" valueReference="354" description="terminal voltage of motor 4 (equivalent DC motor, no inductance): motor[4].resistance * motor[4].current + motor[4].backEmfConstant * motor[4].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].voltage" valueReference="355" description="terminal voltage of motor 5 (equivalent DC motor, no inductance): motor[5].resistance * motor[5].current + motor[5].backEmfConstant * motor[5].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].voltage" valueReference="356" description="terminal voltage of motor 6 (equivalent DC motor, no inductance): motor[6].resistance * motor[6].current + motor[6].backEmfConstant * motor[6].speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].electricalPower" valueReference="361" description="electrical power drawn by motor 1: motor[1].voltage * motor[1].current (copper loss plus mechanical power when Ke = Kt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].electricalPower" valueReference="362" description="electrical power drawn by motor 2: motor[2].voltage * motor[2].current (copper loss plus mechanical power when Ke = Kt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].electricalPower" valueReference="363" description="electrical power drawn by motor 3: motor[3].voltage * motor[3].current (copper loss plus mechanical power when Ke = Kt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].electricalPower" valueReference="364" description="electrical power drawn by motor 4: motor[4].voltage * motor[4].current (copper loss plus mechanical power when Ke = Kt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].electricalPower" valueReference="365" description="electrical power drawn by motor 5: motor[5].voltage * motor[5].current (copper loss plus mechanical power when Ke = Kt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].electricalPower" valueReference="366" description="electrical power drawn by motor 6: motor[6].voltage * motor[6].current (copper loss plus mechanical power when Ke = Kt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.x" valueReference="400" description="x of the TCP in WORLD" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.y" valueReference="401" description="y of the TCP in WORLD" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.z" valueReference="402" description="z of the TCP in WORLD (0 at the J2 axis height, 0.450 m above the base plate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.w" valueReference="403" description="Fanuc W of the tool frame in WORLD (rotation about x; R = Rz(r) Ry(p) Rx(w))" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.p" valueReference="404" description="Fanuc P of the tool frame in WORLD (rotation about y), in [-90, 90] deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.r" valueReference="405" description="Fanuc R of the tool frame in WORLD (rotation about z); 0 at P = +-90 deg (gimbal lock)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.vx" valueReference="406" description="x of the TCP linear velocity in WORLD" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.vy" valueReference="407" description="y of the TCP linear velocity in WORLD" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.vz" valueReference="408" description="z of the TCP linear velocity in WORLD" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="drives.energy" valueReference="500" description="work done by the six driving torques on the motor shafts since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="friction.energy" valueReference="501" description="energy dissipated by friction since the start: internal friction model minus the work of the drive[i].friction inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="stops.work" valueReference="502" description="work done on the arm by the hard stops since the start (their spring energy included): drives.energy - friction.energy + stops.work = change of kinetic + potential energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="robot.kineticEnergy" valueReference="503" description="kinetic energy of links, payload and motor rotors" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="robot.potentialEnergy" valueReference="504" description="gravitational potential energy of links and payload, zero at the WORLD origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drives.electricalEnergy" valueReference="505" description="electrical energy drawn by the six motors since the start (u i integrated): drives.energy + drives.copperLoss when backEmfConstant = torqueConstant" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="drives.copperLoss" valueReference="506" description="energy lost in the six motors' windings since the start (R i^2 integrated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="der(drives.energy)" valueReference="510" description="derivative of drives.energy: power of the six driving torques on the motor shafts" causality="local" variability="continuous">
      <Real unit="W" derivative="95"/>
    </ScalarVariable>
    <ScalarVariable name="der(friction.energy)" valueReference="511" description="derivative of friction.energy: power dissipated by friction: internal friction model minus the power of the drive[i].friction inputs" causality="local" variability="continuous">
      <Real unit="W" derivative="96"/>
    </ScalarVariable>
    <ScalarVariable name="der(stops.work)" valueReference="512" description="derivative of stops.work: power of the hard stops on the arm" causality="local" variability="continuous">
      <Real unit="W" derivative="97"/>
    </ScalarVariable>
    <ScalarVariable name="der(drives.electricalEnergy)" valueReference="515" description="derivative of drives.electricalEnergy: electrical power drawn by the six motors" causality="local" variability="continuous">
      <Real unit="W" derivative="100"/>
    </ScalarVariable>
    <ScalarVariable name="der(drives.copperLoss)" valueReference="516" description="derivative of drives.copperLoss: copper loss power of the six motors' windings" causality="local" variability="continuous">
      <Real unit="W" derivative="101"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].origin.x" valueReference="1000" description="x of joint 1's origin in WORLD (on the J1 axis at the J2 axis height) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].origin.y" valueReference="1001" description="y of joint 1's origin in WORLD (on the J1 axis at the J2 axis height) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].origin.z" valueReference="1002" description="z of joint 1's origin in WORLD (on the J1 axis at the J2 axis height) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].origin.x" valueReference="1003" description="x of joint 2's origin in link 1's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].origin.y" valueReference="1004" description="y of joint 2's origin in link 1's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].origin.z" valueReference="1005" description="z of joint 2's origin in link 1's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].origin.x" valueReference="1006" description="x of joint 3's origin in link 2's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].origin.y" valueReference="1007" description="y of joint 3's origin in link 2's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].origin.z" valueReference="1008" description="z of joint 3's origin in link 2's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].origin.x" valueReference="1009" description="x of joint 4's origin in link 3's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].origin.y" valueReference="1010" description="y of joint 4's origin in link 3's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].origin.z" valueReference="1011" description="z of joint 4's origin in link 3's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].origin.x" valueReference="1012" description="x of joint 5's origin in link 4's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.615"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].origin.y" valueReference="1013" description="y of joint 5's origin in link 4's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].origin.z" valueReference="1014" description="z of joint 5's origin in link 4's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].origin.x" valueReference="1015" description="x of joint 6's origin in link 5's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].origin.y" valueReference="1016" description="y of joint 6's origin in link 5's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].origin.z" valueReference="1017" description="z of joint 6's origin in link 5's frame (zero pose) [default: exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four forward-kinematics tests (Tables 2-5) to 0.0005 mm]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].mass" valueReference="1018" description="mass of link 1, J1 turret [default: estimate (FANUC publishes no masses): the ~135 kg robot split into moving links (turret 35, upper arm 25, J3 casing with J4 motor 20, forearm 10, wrist 3, flange 0.5 kg) and the fixed base; the stretched arm with 6 kg at the flange then needs ~395 N.m on J2 and ~89 N.m on J3]" causality="parameter" variability="fixed">
      <Real unit="kg" start="35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com.x" valueReference="1019" description="x of link 1's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com.y" valueReference="1020" description="y of link 1's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com.z" valueReference="1021" description="z of link 1's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia.xx" valueReference="1022" description="Ixx of link 1 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.9479166666666666" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia.yy" valueReference="1023" description="Iyy of link 1 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.0572916666666667" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia.zz" valueReference="1024" description="Izz of link 1 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.8239583333333335" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia.xy" valueReference="1025" description="Ixy of link 1 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia.xz" valueReference="1026" description="Ixz of link 1 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia.yz" valueReference="1027" description="Iyz of link 1 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].mass" valueReference="1028" description="mass of link 2, upper arm (J2) [default: estimate (FANUC publishes no masses): the ~135 kg robot split into moving links (turret 35, upper arm 25, J3 casing with J4 motor 20, forearm 10, wrist 3, flange 0.5 kg) and the fixed base; the stretched arm with 6 kg at the flange then needs ~395 N.m on J2 and ~89 N.m on J3]" causality="parameter" variability="fixed">
      <Real unit="kg" start="25" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com.x" valueReference="1029" description="x of link 2's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com.y" valueReference="1030" description="y of link 2's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com.z" valueReference="1031" description="z of link 2's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia.xx" valueReference="1032" description="Ixx of link 2 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.2552083333333333" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia.yy" valueReference="1033" description="Iyy of link 2 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.2127083333333333" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia.zz" valueReference="1034" description="Izz of link 2 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.1241666666666667" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia.xy" valueReference="1035" description="Ixy of link 2 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia.xz" valueReference="1036" description="Ixz of link 2 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia.yz" valueReference="1037" description="Iyz of link 2 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].mass" valueReference="1038" description="mass of link 3, J3 casing with J4 motor [default: estimate (FANUC publishes no masses): the ~135 kg robot split into moving links (turret 35, upper arm 25, J3 casing with J4 motor 20, forearm 10, wrist 3, flange 0.5 kg) and the fixed base; the stretched arm with 6 kg at the flange then needs ~395 N.m on J2 and ~89 N.m on J3]" causality="parameter" variability="fixed">
      <Real unit="kg" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com.x" valueReference="1039" description="x of link 3's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="-0.05"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com.y" valueReference="1040" description="y of link 3's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com.z" valueReference="1041" description="z of link 3's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia.xx" valueReference="1042" description="Ixx of link 3 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.18483333333333332" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia.yy" valueReference="1043" description="Iyy of link 3 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.25416666666666665" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia.zz" valueReference="1044" description="Izz of link 3 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.23066666666666666" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia.xy" valueReference="1045" description="Ixy of link 3 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia.xz" valueReference="1046" description="Ixz of link 3 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia.yz" valueReference="1047" description="Iyz of link 3 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].mass" valueReference="1048" description="mass of link 4, forearm (J4) [default: estimate (FANUC publishes no masses): the ~135 kg robot split into moving links (turret 35, upper arm 25, J3 casing with J4 motor 20, forearm 10, wrist 3, flange 0.5 kg) and the fixed base; the stretched arm with 6 kg at the flange then needs ~395 N.m on J2 and ~89 N.m on J3]" causality="parameter" variability="fixed">
      <Real unit="kg" start="10" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com.x" valueReference="1049" description="x of link 4's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com.y" valueReference="1050" description="y of link 4's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com.z" valueReference="1051" description="z of link 4's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia.xx" valueReference="1052" description="Ixx of link 4 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.023999999999999997" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia.yy" valueReference="1053" description="Iyy of link 4 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.33233333333333337" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia.zz" valueReference="1054" description="Izz of link 4 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.33233333333333337" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia.xy" valueReference="1055" description="Ixy of link 4 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia.xz" valueReference="1056" description="Ixz of link 4 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia.yz" valueReference="1057" description="Iyz of link 4 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].mass" valueReference="1058" description="mass of link 5, wrist (J5) [default: estimate (FANUC publishes no masses): the ~135 kg robot split into moving links (turret 35, upper arm 25, J3 casing with J4 motor 20, forearm 10, wrist 3, flange 0.5 kg) and the fixed base; the stretched arm with 6 kg at the flange then needs ~395 N.m on J2 and ~89 N.m on J3]" causality="parameter" variability="fixed">
      <Real unit="kg" start="3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com.x" valueReference="1059" description="x of link 5's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com.y" valueReference="1060" description="y of link 5's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com.z" valueReference="1061" description="z of link 5's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia.xx" valueReference="1062" description="Ixx of link 5 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.005000000000000001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia.yy" valueReference="1063" description="Iyy of link 5 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.007400000000000001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia.zz" valueReference="1064" description="Izz of link 5 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.007400000000000001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia.xy" valueReference="1065" description="Ixy of link 5 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia.xz" valueReference="1066" description="Ixz of link 5 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia.yz" valueReference="1067" description="Iyz of link 5 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].mass" valueReference="1068" description="mass of link 6, flange (J6) [default: estimate (FANUC publishes no masses): the ~135 kg robot split into moving links (turret 35, upper arm 25, J3 casing with J4 motor 20, forearm 10, wrist 3, flange 0.5 kg) and the fixed base; the stretched arm with 6 kg at the flange then needs ~395 N.m on J2 and ~89 N.m on J3]" causality="parameter" variability="fixed">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com.x" valueReference="1069" description="x of link 6's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com.y" valueReference="1070" description="y of link 6's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com.z" valueReference="1071" description="z of link 6's centre of mass in its frame [default: estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia.xx" valueReference="1072" description="Ixx of link 6 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0005333333333333334" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia.yy" valueReference="1073" description="Iyy of link 6 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.00028333333333333335" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia.zz" valueReference="1074" description="Izz of link 6 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.00028333333333333335" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia.xy" valueReference="1075" description="Ixy of link 6 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia.xz" valueReference="1076" description="Ixz of link 6 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia.yz" valueReference="1077" description="Iyz of link 6 about its centre of mass, link frame [default: estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU documentation)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="1078" description="payload mass carried by the flange [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com.x" valueReference="1079" description="x of the payload's centre of mass in the flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com.y" valueReference="1080" description="y of the payload's centre of mass in the flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com.z" valueReference="1081" description="z of the payload's centre of mass in the flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia.xx" valueReference="1082" description="Ixx of the payload about its centre of mass, flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia.yy" valueReference="1083" description="Iyy of the payload about its centre of mass, flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia.zz" valueReference="1084" description="Izz of the payload about its centre of mass, flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia.xy" valueReference="1085" description="Ixy of the payload about its centre of mass, flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia.xz" valueReference="1086" description="Ixz of the payload about its centre of mass, flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia.yz" valueReference="1087" description="Iyz of the payload about its centre of mass, flange frame [default: no payload (the paper's tests are at the bare flange)]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].ratio" valueReference="1088" description="gear ratio of axis 1: motor speed / joint speed (the paper's mechanical advantage) [default: estimate: the ratio that lets a ~4000 rpm servo reach the joint's maximum speed (FANUC publishes no ratios)]" causality="parameter" variability="fixed">
      <Real start="160" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].rotorInertia" valueReference="1089" description="rotor inertia of motor 1 on its shaft; the joint sees ratio^2 times it [default: estimate: rotor inertia of FANUC alpha-iS class servos of this size]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].viscous" valueReference="1090" description="viscous friction coefficient on motor shaft 1 [default: estimate: ~5 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m) lost at 4000 rpm]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].coulomb" valueReference="1091" description="Coulomb friction torque on motor shaft 1, smoothed by tanh(speed / coulombSpeed) [default: estimate: ~4 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m)]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].coulombSpeed" valueReference="1092" description="motor speed at which motor 1's Coulomb friction reaches tanh(1) = 76 % of its value [default: choice: 10 rad/s (~95 rpm, 2 % of top speed) keeps the friction smooth enough for the default step]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="10" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].ratio" valueReference="1093" description="gear ratio of axis 2: motor speed / joint speed (the paper's mechanical advantage) [default: estimate: the ratio that lets a ~4000 rpm servo reach the joint's maximum speed (FANUC publishes no ratios)]" causality="parameter" variability="fixed">
      <Real start="150" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].rotorInertia" valueReference="1094" description="rotor inertia of motor 2 on its shaft; the joint sees ratio^2 times it [default: estimate: rotor inertia of FANUC alpha-iS class servos of this size]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].viscous" valueReference="1095" description="viscous friction coefficient on motor shaft 2 [default: estimate: ~5 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m) lost at 4000 rpm]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].coulomb" valueReference="1096" description="Coulomb friction torque on motor shaft 2, smoothed by tanh(speed / coulombSpeed) [default: estimate: ~4 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m)]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].coulombSpeed" valueReference="1097" description="motor speed at which motor 2's Coulomb friction reaches tanh(1) = 76 % of its value [default: choice: 10 rad/s (~95 rpm, 2 % of top speed) keeps the friction smooth enough for the default step]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="10" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].ratio" valueReference="1098" description="gear ratio of axis 3: motor speed / joint speed (the paper's mechanical advantage) [default: estimate: the ratio that lets a ~4000 rpm servo reach the joint's maximum speed (FANUC publishes no ratios)]" causality="parameter" variability="fixed">
      <Real start="140" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].rotorInertia" valueReference="1099" description="rotor inertia of motor 3 on its shaft; the joint sees ratio^2 times it [default: estimate: rotor inertia of FANUC alpha-iS class servos of this size]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].viscous" valueReference="1100" description="viscous friction coefficient on motor shaft 3 [default: estimate: ~5 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m) lost at 4000 rpm]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].coulomb" valueReference="1101" description="Coulomb friction torque on motor shaft 3, smoothed by tanh(speed / coulombSpeed) [default: estimate: ~4 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m)]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].coulombSpeed" valueReference="1102" description="motor speed at which motor 3's Coulomb friction reaches tanh(1) = 76 % of its value [default: choice: 10 rad/s (~95 rpm, 2 % of top speed) keeps the friction smooth enough for the default step]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="10" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].ratio" valueReference="1103" description="gear ratio of axis 4: motor speed / joint speed (the paper's mechanical advantage) [default: estimate: the ratio that lets a ~4000 rpm servo reach the joint's maximum speed (FANUC publishes no ratios)]" causality="parameter" variability="fixed">
      <Real start="60" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].rotorInertia" valueReference="1104" description="rotor inertia of motor 4 on its shaft; the joint sees ratio^2 times it [default: estimate: rotor inertia of FANUC alpha-iS class servos of this size]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.00015" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].viscous" valueReference="1105" description="viscous friction coefficient on motor shaft 4 [default: estimate: ~5 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m) lost at 4000 rpm]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0002" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].coulomb" valueReference="1106" description="Coulomb friction torque on motor shaft 4, smoothed by tanh(speed / coulombSpeed) [default: estimate: ~4 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m)]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.06" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].coulombSpeed" valueReference="1107" description="motor speed at which motor 4's Coulomb friction reaches tanh(1) = 76 % of its value [default: choice: 10 rad/s (~95 rpm, 2 % of top speed) keeps the friction smooth enough for the default step]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="10" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].ratio" valueReference="1108" description="gear ratio of axis 5: motor speed / joint speed (the paper's mechanical advantage) [default: estimate: the ratio that lets a ~4000 rpm servo reach the joint's maximum speed (FANUC publishes no ratios)]" causality="parameter" variability="fixed">
      <Real start="60" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].rotorInertia" valueReference="1109" description="rotor inertia of motor 5 on its shaft; the joint sees ratio^2 times it [default: estimate: rotor inertia of FANUC alpha-iS class servos of this size]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.00015" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].viscous" valueReference="1110" description="viscous friction coefficient on motor shaft 5 [default: estimate: ~5 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m) lost at 4000 rpm]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0002" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].coulomb" valueReference="1111" description="Coulomb friction torque on motor shaft 5, smoothed by tanh(speed / coulombSpeed) [default: estimate: ~4 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m)]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.06" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].coulombSpeed" valueReference="1112" description="motor speed at which motor 5's Coulomb friction reaches tanh(1) = 76 % of its value [default: choice: 10 rad/s (~95 rpm, 2 % of top speed) keeps the friction smooth enough for the default step]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="10" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].ratio" valueReference="1113" description="gear ratio of axis 6: motor speed / joint speed (the paper's mechanical advantage) [default: estimate: the ratio that lets a ~4000 rpm servo reach the joint's maximum speed (FANUC publishes no ratios)]" causality="parameter" variability="fixed">
      <Real start="46" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].rotorInertia" valueReference="1114" description="rotor inertia of motor 6 on its shaft; the joint sees ratio^2 times it [default: estimate: rotor inertia of FANUC alpha-iS class servos of this size]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.00015" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].viscous" valueReference="1115" description="viscous friction coefficient on motor shaft 6 [default: estimate: ~5 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m) lost at 4000 rpm]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0002" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].coulomb" valueReference="1116" description="Coulomb friction torque on motor shaft 6, smoothed by tanh(speed / coulombSpeed) [default: estimate: ~4 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m)]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.06" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].coulombSpeed" valueReference="1117" description="motor speed at which motor 6's Coulomb friction reaches tanh(1) = 76 % of its value [default: choice: 10 rad/s (~95 rpm, 2 % of top speed) keeps the friction smooth enough for the default step]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="10" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].lowerLimit" valueReference="1118" description="lower limit of J1; the hard stop acts below it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-2.9670597283903604"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].upperLimit" valueReference="1119" description="upper limit of J1; the hard stop acts above it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.9670597283903604"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].maxSpeed" valueReference="1120" description="maximum speed of J1 (informative: URDF, trajectory generation) [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="2.6179938779914944" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].stopStiffness" valueReference="1121" description="stiffness of J1's hard stops [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="227395.68540109877" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].stopDamping" valueReference="1122" description="damping of J1's hard stops, only while past a limit [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="3377.8404211397456" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].lowerLimit" valueReference="1123" description="lower limit of J2; the hard stop acts below it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].upperLimit" valueReference="1124" description="upper limit of J2; the hard stop acts above it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.792526803190927"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].maxSpeed" valueReference="1125" description="maximum speed of J2 (informative: URDF, trajectory generation) [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="2.792526803190927" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].stopStiffness" valueReference="1126" description="stiffness of J2's hard stops [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="199859.48912205946" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].stopDamping" valueReference="1127" description="damping of J2's hard stops, only while past a limit [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="2968.805057642354" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].lowerLimit" valueReference="1128" description="lower limit of J3 (controller convention: relative to the horizontal); the hard stop acts below it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-2.9670597283903604"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].upperLimit" valueReference="1129" description="upper limit of J3 (controller convention: relative to the horizontal); the hard stop acts above it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.9670597283903604"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].maxSpeed" valueReference="1130" description="maximum speed of J3 (informative: URDF, trajectory generation) [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="2.9670597283903604" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].stopStiffness" valueReference="1131" description="stiffness of J3's hard stops [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="174099.82163521627" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].stopDamping" valueReference="1132" description="damping of J3's hard stops, only while past a limit [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="2586.1590724351177" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].lowerLimit" valueReference="1133" description="lower limit of J4; the hard stop acts below it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-3.3161255787892263"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].upperLimit" valueReference="1134" description="upper limit of J4; the hard stop acts above it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="3.3161255787892263"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].maxSpeed" valueReference="1135" description="maximum speed of J4 (informative: URDF, trajectory generation) [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="6.981317007977318" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].stopStiffness" valueReference="1136" description="stiffness of J4's hard stops [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="4796.627738929426" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].stopDamping" valueReference="1137" description="damping of J4's hard stops, only while past a limit [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="71.25132138341648" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].lowerLimit" valueReference="1138" description="lower limit of J5; the hard stop acts below it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-2.443460952792061"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].upperLimit" valueReference="1139" description="upper limit of J5; the hard stop acts above it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.443460952792061"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].maxSpeed" valueReference="1140" description="maximum speed of J5 (informative: URDF, trajectory generation) [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="6.981317007977318" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].stopStiffness" valueReference="1141" description="stiffness of J5's hard stops [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="4796.627738929426" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].stopDamping" valueReference="1142" description="damping of J5's hard stops, only while past a limit [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="71.25132138341648" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].lowerLimit" valueReference="1143" description="lower limit of J6; the hard stop acts below it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].upperLimit" valueReference="1144" description="upper limit of J6; the hard stop acts above it [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].maxSpeed" valueReference="1145" description="maximum speed of J6 (informative: URDF, trajectory generation) [default: FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="9.075712110370514" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].stopStiffness" valueReference="1146" description="stiffness of J6's hard stops [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="2819.351193215185" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].stopDamping" valueReference="1147" description="damping of J6's hard stops, only while past a limit [default: choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step]" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="41.8799433464748" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.x" valueReference="1148" description="x of the gravitational acceleration in WORLD (wall or ceiling mounting: rotate it) [default: standard gravity, floor mounting]" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.y" valueReference="1149" description="y of the gravitational acceleration in WORLD (wall or ceiling mounting: rotate it) [default: standard gravity, floor mounting]" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.z" valueReference="1150" description="z of the gravitational acceleration in WORLD (wall or ceiling mounting: rotate it) [default: standard gravity, floor mounting]" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="-9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="tool.x" valueReference="1151" description="x of the TCP in the flange frame [default: TCP at the flange centre, as in the paper's tests]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.y" valueReference="1152" description="y of the TCP in the flange frame [default: TCP at the flange centre, as in the paper's tests]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.z" valueReference="1153" description="z of the TCP in the flange frame [default: TCP at the flange centre, as in the paper's tests]" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.w" valueReference="1154" description="Fanuc W of the tool frame relative to the flange frame [default: TCP at the flange centre, as in the paper's tests]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.p" valueReference="1155" description="Fanuc P of the tool frame relative to the flange frame [default: TCP at the flange centre, as in the paper's tests]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.r" valueReference="1156" description="Fanuc R of the tool frame relative to the flange frame [default: TCP at the flange centre, as in the paper's tests]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].torqueConstant" valueReference="1157" description="torque constant Kt of motor 1: motor[1].current = the driving torque delivered / Kt [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.6" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].backEmfConstant" valueReference="1158" description="back-EMF constant Ke of motor 1: motor[1].voltage = R i + Ke motor[1].speed; Ke = Kt in SI for an ideal machine (otherwise the electrical energy is not drive work + copper loss) [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="V.s/rad" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].resistance" valueReference="1159" description="winding resistance R of motor 1 (equivalent DC motor; no inductance: L/R of a few ms is below the communication step) [default: estimate: copper loss at the rated torque of a few % of the rated output: J1-J3 (alpha-iS 8 class, ~8 N.m, ~2.5 kW) ~100 W at 13 A gives ~0.6 ohm; J4-J6 (beta/alpha-iS 1-2 class, ~1.5 N.m, ~0.5 kW) ~30 W at 2.5 A gives ~5 ohm]" causality="parameter" variability="fixed">
      <Real unit="ohm" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].torqueConstant" valueReference="1160" description="torque constant Kt of motor 2: motor[2].current = the driving torque delivered / Kt [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.6" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].backEmfConstant" valueReference="1161" description="back-EMF constant Ke of motor 2: motor[2].voltage = R i + Ke motor[2].speed; Ke = Kt in SI for an ideal machine (otherwise the electrical energy is not drive work + copper loss) [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="V.s/rad" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].resistance" valueReference="1162" description="winding resistance R of motor 2 (equivalent DC motor; no inductance: L/R of a few ms is below the communication step) [default: estimate: copper loss at the rated torque of a few % of the rated output: J1-J3 (alpha-iS 8 class, ~8 N.m, ~2.5 kW) ~100 W at 13 A gives ~0.6 ohm; J4-J6 (beta/alpha-iS 1-2 class, ~1.5 N.m, ~0.5 kW) ~30 W at 2.5 A gives ~5 ohm]" causality="parameter" variability="fixed">
      <Real unit="ohm" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].torqueConstant" valueReference="1163" description="torque constant Kt of motor 3: motor[3].current = the driving torque delivered / Kt [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.6" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].backEmfConstant" valueReference="1164" description="back-EMF constant Ke of motor 3: motor[3].voltage = R i + Ke motor[3].speed; Ke = Kt in SI for an ideal machine (otherwise the electrical energy is not drive work + copper loss) [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="V.s/rad" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].resistance" valueReference="1165" description="winding resistance R of motor 3 (equivalent DC motor; no inductance: L/R of a few ms is below the communication step) [default: estimate: copper loss at the rated torque of a few % of the rated output: J1-J3 (alpha-iS 8 class, ~8 N.m, ~2.5 kW) ~100 W at 13 A gives ~0.6 ohm; J4-J6 (beta/alpha-iS 1-2 class, ~1.5 N.m, ~0.5 kW) ~30 W at 2.5 A gives ~5 ohm]" causality="parameter" variability="fixed">
      <Real unit="ohm" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].torqueConstant" valueReference="1166" description="torque constant Kt of motor 4: motor[4].current = the driving torque delivered / Kt [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.6" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].backEmfConstant" valueReference="1167" description="back-EMF constant Ke of motor 4: motor[4].voltage = R i + Ke motor[4].speed; Ke = Kt in SI for an ideal machine (otherwise the electrical energy is not drive work + copper loss) [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="V.s/rad" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].resistance" valueReference="1168" description="winding resistance R of motor 4 (equivalent DC motor; no inductance: L/R of a few ms is below the communication step) [default: estimate: copper loss at the rated torque of a few % of the rated output: J1-J3 (alpha-iS 8 class, ~8 N.m, ~2.5 kW) ~100 W at 13 A gives ~0.6 ohm; J4-J6 (beta/alpha-iS 1-2 class, ~1.5 N.m, ~0.5 kW) ~30 W at 2.5 A gives ~5 ohm]" causality="parameter" variability="fixed">
      <Real unit="ohm" start="5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].torqueConstant" valueReference="1169" description="torque constant Kt of motor 5: motor[5].current = the driving torque delivered / Kt [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.6" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].backEmfConstant" valueReference="1170" description="back-EMF constant Ke of motor 5: motor[5].voltage = R i + Ke motor[5].speed; Ke = Kt in SI for an ideal machine (otherwise the electrical energy is not drive work + copper loss) [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="V.s/rad" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[5].resistance" valueReference="1171" description="winding resistance R of motor 5 (equivalent DC motor; no inductance: L/R of a few ms is below the communication step) [default: estimate: copper loss at the rated torque of a few % of the rated output: J1-J3 (alpha-iS 8 class, ~8 N.m, ~2.5 kW) ~100 W at 13 A gives ~0.6 ohm; J4-J6 (beta/alpha-iS 1-2 class, ~1.5 N.m, ~0.5 kW) ~30 W at 2.5 A gives ~5 ohm]" causality="parameter" variability="fixed">
      <Real unit="ohm" start="5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].torqueConstant" valueReference="1172" description="torque constant Kt of motor 6: motor[6].current = the driving torque delivered / Kt [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.6" min="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].backEmfConstant" valueReference="1173" description="back-EMF constant Ke of motor 6: motor[6].voltage = R i + Ke motor[6].speed; Ke = Kt in SI for an ideal machine (otherwise the electrical energy is not drive work + copper loss) [default: estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class (J4-J6) motors; Kt = Ke in SI for an ideal machine]" causality="parameter" variability="fixed">
      <Real unit="V.s/rad" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor[6].resistance" valueReference="1174" description="winding resistance R of motor 6 (equivalent DC motor; no inductance: L/R of a few ms is below the communication step) [default: estimate: copper loss at the rated torque of a few % of the rated output: J1-J3 (alpha-iS 8 class, ~8 N.m, ~2.5 kW) ~100 W at 13 A gives ~0.6 ohm; J4-J6 (beta/alpha-iS 1-2 class, ~1.5 N.m, ~0.5 kW) ~30 W at 2.5 A gives ~5 ohm]" causality="parameter" variability="fixed">
      <Real unit="ohm" start="5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].peakTorque" valueReference="1175" description="peak torque of drive 1 on motor shaft 1, &gt; 0: a drive[1].torque beyond it is delivered as +-peakTorque (drive[1].saturated); the friction input is not limited [default: estimate: about 3 times the rated torque of the servo class assumed for the other drive estimates (alpha-iS 8 class ~8 N.m on J1-J3, beta/alpha-iS 1-2 class ~1.5 N.m on J4-J6), the short-time overload AC servo amplifiers typically allow for accelerating; 24 N.m on J2 is 3600 N.m at the joint, about 9 times the 395 N.m that the stretched arm with 6 kg needs to hold still]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="24" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].peakTorque" valueReference="1176" description="peak torque of drive 2 on motor shaft 2, &gt; 0: a drive[2].torque beyond it is delivered as +-peakTorque (drive[2].saturated); the friction input is not limited [default: estimate: about 3 times the rated torque of the servo class assumed for the other drive estimates (alpha-iS 8 class ~8 N.m on J1-J3, beta/alpha-iS 1-2 class ~1.5 N.m on J4-J6), the short-time overload AC servo amplifiers typically allow for accelerating; 24 N.m on J2 is 3600 N.m at the joint, about 9 times the 395 N.m that the stretched arm with 6 kg needs to hold still]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="24" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].peakTorque" valueReference="1177" description="peak torque of drive 3 on motor shaft 3, &gt; 0: a drive[3].torque beyond it is delivered as +-peakTorque (drive[3].saturated); the friction input is not limited [default: estimate: about 3 times the rated torque of the servo class assumed for the other drive estimates (alpha-iS 8 class ~8 N.m on J1-J3, beta/alpha-iS 1-2 class ~1.5 N.m on J4-J6), the short-time overload AC servo amplifiers typically allow for accelerating; 24 N.m on J2 is 3600 N.m at the joint, about 9 times the 395 N.m that the stretched arm with 6 kg needs to hold still]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="24" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].peakTorque" valueReference="1178" description="peak torque of drive 4 on motor shaft 4, &gt; 0: a drive[4].torque beyond it is delivered as +-peakTorque (drive[4].saturated); the friction input is not limited [default: estimate: about 3 times the rated torque of the servo class assumed for the other drive estimates (alpha-iS 8 class ~8 N.m on J1-J3, beta/alpha-iS 1-2 class ~1.5 N.m on J4-J6), the short-time overload AC servo amplifiers typically allow for accelerating; 24 N.m on J2 is 3600 N.m at the joint, about 9 times the 395 N.m that the stretched arm with 6 kg needs to hold still]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="4.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].peakTorque" valueReference="1179" description="peak torque of drive 5 on motor shaft 5, &gt; 0: a drive[5].torque beyond it is delivered as +-peakTorque (drive[5].saturated); the friction input is not limited [default: estimate: about 3 times the rated torque of the servo class assumed for the other drive estimates (alpha-iS 8 class ~8 N.m on J1-J3, beta/alpha-iS 1-2 class ~1.5 N.m on J4-J6), the short-time overload AC servo amplifiers typically allow for accelerating; 24 N.m on J2 is 3600 N.m at the joint, about 9 times the 395 N.m that the stretched arm with 6 kg needs to hold still]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="4.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].peakTorque" valueReference="1180" description="peak torque of drive 6 on motor shaft 6, &gt; 0: a drive[6].torque beyond it is delivered as +-peakTorque (drive[6].saturated); the friction input is not limited [default: estimate: about 3 times the rated torque of the servo class assumed for the other drive estimates (alpha-iS 8 class ~8 N.m on J1-J3, beta/alpha-iS 1-2 class ~1.5 N.m on J4-J6), the short-time overload AC servo amplifiers typically allow for accelerating; 24 N.m on J2 is 3600 N.m at the joint, about 9 times the 395 N.m that the stretched arm with 6 kg needs to hold still]" causality="parameter" variability="fixed">
      <Real unit="N.m" start="4.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="2000" description="internal RK4 step; each communication step ends exactly on its end time with a shorter last substep" causality="parameter" variability="fixed">
      <Real unit="s" start="0.001" min="0.0000001" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="hardStops.enabled" valueReference="2001" description="hard stops (stiff spring-dampers) past the joint limits on or off" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="hardStops.eventIndicators" valueReference="2002" description="model exchange: each joint's hard-stop switches (entering a stop, end of the damping ramp, release) are an event indicator, and between events the stops are held on their branches, so that a variable-step solver steps exactly to each switch; false: no event, the stop torque is the piecewise function of the state and the solver's step-size control meets its kinks. No effect in co-simulation, whose integrator locates the switches itself" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].initialAngle" valueReference="2011" description="angle of J1 at the start time; within [joint[1].lowerLimit, joint[1].upperLimit] unless hardStops.enabled = false [default: the zero pose]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].initialAngle" valueReference="2012" description="angle of J2 at the start time; within [joint[2].lowerLimit, joint[2].upperLimit] unless hardStops.enabled = false [default: the zero pose]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].initialAngle" valueReference="2013" description="angle of J3 (controller convention: forearm relative to the horizontal; physical J3 axis = J2 + J3) at the start time; within [joint[3].lowerLimit, joint[3].upperLimit] unless hardStops.enabled = false [default: the zero pose]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].initialAngle" valueReference="2014" description="angle of J4 at the start time; within [joint[4].lowerLimit, joint[4].upperLimit] unless hardStops.enabled = false [default: the zero pose]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].initialAngle" valueReference="2015" description="angle of J5 at the start time; within [joint[5].lowerLimit, joint[5].upperLimit] unless hardStops.enabled = false [default: the zero pose]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].initialAngle" valueReference="2016" description="angle of J6 at the start time; within [joint[6].lowerLimit, joint[6].upperLimit] unless hardStops.enabled = false [default: the zero pose]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].initialSpeed" valueReference="2021" description="speed of J1 at the start time [default: at rest]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].initialSpeed" valueReference="2022" description="speed of J2 at the start time [default: at rest]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].initialSpeed" valueReference="2023" description="speed of J3 (controller convention: forearm relative to the horizontal; physical J3 axis = J2 + J3) at the start time [default: at rest]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].initialSpeed" valueReference="2024" description="speed of J4 at the start time [default: at rest]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].initialSpeed" valueReference="2025" description="speed of J5 at the start time [default: at rest]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].initialSpeed" valueReference="2026" description="speed of J6 at the start time [default: at rest]" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="15" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="16" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="17" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="20" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="21" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="23" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="24" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="25" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="28" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="21" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="21 22" dependenciesKind="dependent dependent"/>
      <Unknown index="53" dependencies="23" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies="24" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="25" dependenciesKind="dependent"/>
      <Unknown index="56" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="57" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="59" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="60" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="2 26" dependenciesKind="dependent dependent"/>
      <Unknown index="63" dependencies="3 27" dependenciesKind="dependent dependent"/>
      <Unknown index="64" dependencies="4 27 28" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="65" dependencies="5 29" dependenciesKind="dependent dependent"/>
      <Unknown index="66" dependencies="6 30" dependenciesKind="dependent dependent"/>
      <Unknown index="67" dependencies="7 31" dependenciesKind="dependent dependent"/>
      <Unknown index="68" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="73" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="2 26" dependenciesKind="dependent dependent"/>
      <Unknown index="75" dependencies="3 27" dependenciesKind="dependent dependent"/>
      <Unknown index="76" dependencies="4 27 28" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="77" dependencies="5 29" dependenciesKind="dependent dependent"/>
      <Unknown index="78" dependencies="6 30" dependenciesKind="dependent dependent"/>
      <Unknown index="79" dependencies="7 31" dependenciesKind="dependent dependent"/>
      <Unknown index="80" dependencies="2 26" dependenciesKind="dependent dependent"/>
      <Unknown index="81" dependencies="3 27" dependenciesKind="dependent dependent"/>
      <Unknown index="82" dependencies="4 27 28" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="83" dependencies="5 29" dependenciesKind="dependent dependent"/>
      <Unknown index="84" dependencies="6 30" dependenciesKind="dependent dependent"/>
      <Unknown index="85" dependencies="7 31" dependenciesKind="dependent dependent"/>
      <Unknown index="86" dependencies="20 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="20 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="20 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="20 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="20 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="20 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="95" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="96" dependenciesKind="dependent"/>
      <Unknown index="97" dependencies="97" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="20 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="100" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="101" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="26" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="28" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="2 3 4 5 6 7 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="8 9 10 11 12 13 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="20 21 22 23 24 25 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="2 3 4 5 6 7 26 27 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20" dependencies="291" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="292" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="293" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="294" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="295" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="296" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="297" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="298" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="299" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="300" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="301" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="302" dependenciesKind="dependent"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
