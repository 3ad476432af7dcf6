<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Fanuc AM100iB controller" guid="{c988791b-abc8-6d10-c27a-ef5c26f63b78}" description="Controller of the Fanuc AM100iB: a synchronised point-to-point reference trajectory (quintic time scaling, all moving joints start and stop together, within the joint speed limits times the speed override, dwells before and after; one of the paper's 11 experiments or given start and stop angles) and computed-torque control (inverse dynamics of its robot model, the robot FMU's parameters declared here too, at the reference, through the gears and rotor inertias, friction feedforward, PD feedback critically damped at control.bandwidth; after each step on the state predicted one step ahead with the robot model, for Jacobi masters; within the drives' peak torques). Measured joint angles and speeds in, driving torque of each motor out. With reference.source = 1 it follows a reference streamed by the master instead (reference[i].external.angle/speed/acceleration: a jog or a pose stream)." version="0.1.0" license="MIT" generationTool="fanuc_am100ib 0.1.0 (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FanucAM100iBController" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="FanucAM100iBController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <Unit name="V.s/rad">
      <BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/>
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
  <DefaultExperiment startTime="0" stopTime="2.1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].torque" valueReference="101" description="driving torque for motor shaft 1 (the robot's drive[1].torque): inverse dynamics at the reference (rotor inertia included) through the gear, plus the friction model at the reference speed, plus PD feedback on the measured angles and speeds when they are set, after a step on the state predicted for the step's end (for a Jacobi master; control.prediction); within the drive's peak torque drive[1].peakTorque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].torque" valueReference="102" description="driving torque for motor shaft 2 (the robot's drive[2].torque): inverse dynamics at the reference (rotor inertia included) through the gear, plus the friction model at the reference speed, plus PD feedback on the measured angles and speeds when they are set, after a step on the state predicted for the step's end (for a Jacobi master; control.prediction); within the drive's peak torque drive[2].peakTorque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].torque" valueReference="103" description="driving torque for motor shaft 3 (the robot's drive[3].torque): inverse dynamics at the reference (rotor inertia included) through the gear, plus the friction model at the reference speed, plus PD feedback on the measured angles and speeds when they are set, after a step on the state predicted for the step's end (for a Jacobi master; control.prediction); within the drive's peak torque drive[3].peakTorque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].torque" valueReference="104" description="driving torque for motor shaft 4 (the robot's drive[4].torque): inverse dynamics at the reference (rotor inertia included) through the gear, plus the friction model at the reference speed, plus PD feedback on the measured angles and speeds when they are set, after a step on the state predicted for the step's end (for a Jacobi master; control.prediction); within the drive's peak torque drive[4].peakTorque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[5].torque" valueReference="105" description="driving torque for motor shaft 5 (the robot's drive[5].torque): inverse dynamics at the reference (rotor inertia included) through the gear, plus the friction model at the reference speed, plus PD feedback on the measured angles and speeds when they are set, after a step on the state predicted for the step's end (for a Jacobi master; control.prediction); within the drive's peak torque drive[5].peakTorque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[6].torque" valueReference="106" description="driving torque for motor shaft 6 (the robot's drive[6].torque): inverse dynamics at the reference (rotor inertia included) through the gear, plus the friction model at the reference speed, plus PD feedback on the measured angles and speeds when they are set, after a step on the state predicted for the step's end (for a Jacobi master; control.prediction); within the drive's peak torque drive[6].peakTorque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].angle" valueReference="201" description="measured angle of J1 (the robot's joint[1].angle)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].angle" valueReference="202" description="measured angle of J2 (the robot's joint[2].angle)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].angle" valueReference="203" description="measured angle of J3 (controller convention: forearm relative to the horizontal) (the robot's joint[3].angle)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].angle" valueReference="204" description="measured angle of J4 (the robot's joint[4].angle)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].angle" valueReference="205" description="measured angle of J5 (the robot's joint[5].angle)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].angle" valueReference="206" description="measured angle of J6 (the robot's joint[6].angle)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].speed" valueReference="211" description="measured speed of J1 (the robot's joint[1].speed)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].speed" valueReference="212" description="measured speed of J2 (the robot's joint[2].speed)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].speed" valueReference="213" description="measured speed of J3 (controller convention: forearm relative to the horizontal) (the robot's joint[3].speed)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].speed" valueReference="214" description="measured speed of J4 (the robot's joint[4].speed)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].speed" valueReference="215" description="measured speed of J5 (the robot's joint[5].speed)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].speed" valueReference="216" description="measured speed of J6 (the robot's joint[6].speed)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[1].angle" valueReference="301" description="reference angle of J1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference[2].angle" valueReference="302" description="reference angle of J2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference[3].angle" valueReference="303" description="reference angle of J3 (controller convention: forearm relative to the horizontal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference[4].angle" valueReference="304" description="reference angle of J4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference[5].angle" valueReference="305" description="reference angle of J5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference[6].angle" valueReference="306" description="reference angle of J6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference[1].speed" valueReference="311" description="reference speed of J1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="reference[2].speed" valueReference="312" description="reference speed of J2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="reference[3].speed" valueReference="313" description="reference speed of J3 (controller convention: forearm relative to the horizontal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="reference[4].speed" valueReference="314" description="reference speed of J4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="reference[5].speed" valueReference="315" description="reference speed of J5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="reference[6].speed" valueReference="316" description="reference speed of J6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tracking[1].error" valueReference="321" description="tracking error of J1: reference[1].angle - joint[1].angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tracking[2].error" valueReference="322" description="tracking error of J2: reference[2].angle - joint[2].angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tracking[3].error" valueReference="323" description="tracking error of J3: reference[3].angle - joint[3].angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tracking[4].error" valueReference="324" description="tracking error of J4: reference[4].angle - joint[4].angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tracking[5].error" valueReference="325" description="tracking error of J5: reference[5].angle - joint[5].angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tracking[6].error" valueReference="326" description="tracking error of J6: reference[6].angle - joint[6].angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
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
    <ScalarVariable name="hardStops.enabled" valueReference="2001" description="hard stops (stiff spring-dampers) past the joint limits on or off" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start[1]" valueReference="3001" description="start angle of J1 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start[2]" valueReference="3002" description="start angle of J2 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.6108652381980153"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start[3]" valueReference="3003" description="start angle of J3 (controller convention: forearm relative to the horizontal) when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start[4]" valueReference="3004" description="start angle of J4 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.9599310885968813"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start[5]" valueReference="3005" description="start angle of J5 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.3962634015954636"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start[6]" valueReference="3006" description="start angle of J6 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.stop[1]" valueReference="3011" description="stop angle of J1 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.stop[2]" valueReference="3012" description="stop angle of J2 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.stop[3]" valueReference="3013" description="stop angle of J3 (controller convention: forearm relative to the horizontal) when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.stop[4]" valueReference="3014" description="stop angle of J4 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.9599310885968813"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.stop[5]" valueReference="3015" description="stop angle of J5 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-1.3962634015954636"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.stop[6]" valueReference="3016" description="stop angle of J6 when trajectory.experiment = 0 [default: experiment 1's]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.override" valueReference="3020" description="speed override in (0, 1]: every joint stays within override * its maximum speed joint[i].maxSpeed (1 = 100 %)" causality="parameter" variability="fixed">
      <Real start="1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.dwellBefore" valueReference="3021" description="rest at the start pose before the motion" causality="parameter" variability="fixed">
      <Real unit="s" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.dwellAfter" valueReference="3022" description="rest at the stop pose after the motion" causality="parameter" variability="fixed">
      <Real unit="s" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.bandwidth" valueReference="3030" description="natural frequency f &gt; 0 of the PD feedback, both poles of every axis at w = 2 pi f (critically damped): Kp = w^2, Kd = 2 w in acceleration units" causality="parameter" variability="fixed">
      <Real unit="Hz" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="control.prediction" valueReference="3031" description="after each step, the torque for the robot's state predicted one step ahead with the controller's model (true: what a Jacobi master, which steps both FMUs before exchanging, applies next) or for the last measurement (false: a sequential master sets the next measurement before it reads the torque, so its results are the same to the bit, without the prediction's cost; also right for a master that steps the robot first and gives the controller the robot's outputs at the step's end)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.experiment" valueReference="3040" description="the paper's motion experiment 1..11 (its start and stop angles); 0: from trajectory.start[i] to trajectory.stop[i]" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.duration" valueReference="3100" description="whole duration of the trajectory: dwell before, motion, dwell after" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="reference.source" valueReference="4000" description="where the reference comes from: 0 = the built-in trajectory (trajectory.*), 1 = the inputs reference[i].external.angle/speed/acceleration, set by the master at every communication point (a jog or a pose stream)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[1].external.angle" valueReference="4011" description="external reference angle of J1; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[2].external.angle" valueReference="4012" description="external reference angle of J2; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[3].external.angle" valueReference="4013" description="external reference angle of J3 (controller convention: forearm relative to the horizontal); used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[4].external.angle" valueReference="4014" description="external reference angle of J4; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[5].external.angle" valueReference="4015" description="external reference angle of J5; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[6].external.angle" valueReference="4016" description="external reference angle of J6; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[1].external.speed" valueReference="4021" description="external reference speed of J1; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[2].external.speed" valueReference="4022" description="external reference speed of J2; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[3].external.speed" valueReference="4023" description="external reference speed of J3 (controller convention: forearm relative to the horizontal); used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[4].external.speed" valueReference="4024" description="external reference speed of J4; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[5].external.speed" valueReference="4025" description="external reference speed of J5; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[6].external.speed" valueReference="4026" description="external reference speed of J6; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[1].external.acceleration" valueReference="4031" description="external reference acceleration of J1; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[2].external.acceleration" valueReference="4032" description="external reference acceleration of J2; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[3].external.acceleration" valueReference="4033" description="external reference acceleration of J3 (controller convention: forearm relative to the horizontal); used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[4].external.acceleration" valueReference="4034" description="external reference acceleration of J4; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[5].external.acceleration" valueReference="4035" description="external reference acceleration of J5; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[6].external.acceleration" valueReference="4036" description="external reference acceleration of J6; used when reference.source = 1, the reference at the communication point it is set at" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.program" valueReference="5000" description="a Fanuc TP program to play, its text (the .LS file's content: a String every master and an SSP's .ssv can set, kept in the FMU state; a path would depend on the master's working directory): its moves between trajectory.dwellBefore and trajectory.dwellAfter (trajectory.duration their sum with the program's), trajectory.experiment/start/stop/override then unused; refused at the set with the line and the reason when it cannot be read, at the end of initialization when it cannot be planned for the robot's parameters (a position out of reach, a joint limit, a singularity); &quot;&quot; (the default): no program" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="reference.tcp.x" valueReference="5011" description="reference: x of the TCP in WORLD, of the reference angles with the tool frame tool.* (the robot's tcp.x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="reference.tcp.y" valueReference="5012" description="reference: y of the TCP in WORLD, of the reference angles with the tool frame tool.* (the robot's tcp.y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="reference.tcp.z" valueReference="5013" description="reference: z of the TCP in WORLD (0 at the J2 axis height), of the reference angles with the tool frame tool.* (the robot's tcp.z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="reference.tcp.w" valueReference="5014" description="reference: Fanuc W of the tool frame in WORLD (rotation about x; R = Rz(r) Ry(p) Rx(w)), of the reference angles with the tool frame tool.* (the robot's tcp.w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference.tcp.p" valueReference="5015" description="reference: Fanuc P of the tool frame in WORLD (rotation about y), in [-90, 90] deg, of the reference angles with the tool frame tool.* (the robot's tcp.p)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference.tcp.r" valueReference="5016" description="reference: Fanuc R of the tool frame in WORLD (rotation about z); 0 at P = +-90 deg (gimbal lock), of the reference angles with the tool frame tool.* (the robot's tcp.r)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference.tcp.speed" valueReference="5017" description="reference: |linear velocity of the TCP| in WORLD, from the Jacobian and the reference speeds, of the reference angles with the tool frame tool.* (the robot's tcp.speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="program.line" valueReference="5020" description="the program line of the move (or WAIT) running at this time, the later one where a CNT blends two; 0 when no program runs, in the dwells and with reference.source = 1" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="240 246 252" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="21" dependencies="241 247 253" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="22" dependencies="242 248 254" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="23" dependencies="243 249 255" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="24" dependencies="244 250 256" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="25" dependencies="245 251 257" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="26" dependencies="240 246 252" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="27" dependencies="241 247 253" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="28" dependencies="242 248 254" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="29" dependencies="243 249 255" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="30" dependencies="244 250 256" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="31" dependencies="245 251 257" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="32" dependencies="8 240 246 252" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="9 241 247 253" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="10 242 248 254" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="11 243 249 255" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="12 244 250 256" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="13 245 251 257" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="238"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
