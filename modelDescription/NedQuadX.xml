<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NedQuadX" guid="{ba473405-41f5-f1ab-0c32-ff6400ef666a}" description="A 2.7 kg quad-X in NED/FRD with PX4 rotor order and PWM inputs: a third-party test plant (not shipped)" author="The ndosmc developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="ndosmc build.rs" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="NedQuadX" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="NedQuadX" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="us">
      <BaseUnit s="1" factor="1e-06"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages reported with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages reported with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages reported with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages reported with status fmi2Fatal"/>
    <Category name="logEvents" description="Initialization, disturbance onset and other events"/>
    <Category name="logAll" description="Every call of an fmi2 function, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="pwm_1" valueReference="0" description="ESC pulse width, clamped to 1000..2000 us and mapped linearly to motor speed motor_speed_min..motor_speed_max (rotor 1, front right, CCW)" causality="input" variability="continuous">
      <Real unit="us" min="-100000.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pwm_2" valueReference="1" description="ESC pulse width, clamped to 1000..2000 us and mapped linearly to motor speed motor_speed_min..motor_speed_max (rotor 2, rear left, CCW)" causality="input" variability="continuous">
      <Real unit="us" min="-100000.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pwm_3" valueReference="2" description="ESC pulse width, clamped to 1000..2000 us and mapped linearly to motor speed motor_speed_min..motor_speed_max (rotor 3, front left, CW)" causality="input" variability="continuous">
      <Real unit="us" min="-100000.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pwm_4" valueReference="3" description="ESC pulse width, clamped to 1000..2000 us and mapped linearly to motor speed motor_speed_min..motor_speed_max (rotor 4, rear right, CW)" causality="input" variability="continuous">
      <Real unit="us" min="-100000.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pos_n" valueReference="4" description="Position north (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pos_e" valueReference="5" description="Position east (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pos_d" valueReference="6" description="Position down; 0 is the ground (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vel_n" valueReference="7" description="Velocity north (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vel_e" valueReference="8" description="Velocity east (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vel_d" valueReference="9" description="Velocity down (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_w" valueReference="10" description="Attitude quaternion body FRD to NED, Hamilton, scalar part (sampled and held, unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_x" valueReference="11" description="Attitude quaternion, x part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_y" valueReference="12" description="Attitude quaternion, y part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_z" valueReference="13" description="Attitude quaternion, z part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="gyro_x" valueReference="14" description="Body rate about the forward axis, p (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="gyro_y" valueReference="15" description="Body rate about the right axis, q (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="gyro_z" valueReference="16" description="Body rate about the down axis, r (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll" valueReference="17" description="Roll, ZYX Euler angles of the quaternion (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="18" description="Pitch, ZYX Euler angles, nose up positive (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="yaw" valueReference="19" description="Yaw from north, clockwise seen from above, in (-pi, pi] (sampled and held)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed_1" valueReference="20" description="Motor speed (sampled and held; at initialization the speed the pulse width asks for, hence the declared dependency) (rotor 1, front right, CCW)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed_2" valueReference="21" description="Motor speed (sampled and held; at initialization the speed the pulse width asks for, hence the declared dependency) (rotor 2, rear left, CCW)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed_3" valueReference="22" description="Motor speed (sampled and held; at initialization the speed the pulse width asks for, hence the declared dependency) (rotor 3, front left, CW)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed_4" valueReference="23" description="Motor speed (sampled and held; at initialization the speed the pulse width asks for, hence the declared dependency) (rotor 4, rear right, CW)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_pos_n" valueReference="24" description="State: position north" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_pos_e" valueReference="25" description="State: position east" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_pos_d" valueReference="26" description="State: position down" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vel_n" valueReference="27" description="State: velocity north" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_vel_e" valueReference="28" description="State: velocity east" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_vel_d" valueReference="29" description="State: velocity down" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_q_w" valueReference="30" description="State: attitude quaternion, scalar part (not renormalised)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="x_q_x" valueReference="31" description="State: attitude quaternion, x part" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="x_q_y" valueReference="32" description="State: attitude quaternion, y part" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="x_q_z" valueReference="33" description="State: attitude quaternion, z part" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="x_rate_p" valueReference="34" description="State: body rate p" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_rate_q" valueReference="35" description="State: body rate q" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_rate_r" valueReference="36" description="State: body rate r" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_motor_1" valueReference="37" description="State: motor speed 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_motor_2" valueReference="38" description="State: motor speed 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_motor_3" valueReference="39" description="State: motor speed 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_motor_4" valueReference="40" description="State: motor speed 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_pos_n)" valueReference="41" description="Derivative of x_pos_n" causality="local" variability="continuous" initial="calculated">
      <Real derivative="25" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_pos_e)" valueReference="42" description="Derivative of x_pos_e" causality="local" variability="continuous" initial="calculated">
      <Real derivative="26" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_pos_d)" valueReference="43" description="Derivative of x_pos_d" causality="local" variability="continuous" initial="calculated">
      <Real derivative="27" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vel_n)" valueReference="44" description="Derivative of x_vel_n" causality="local" variability="continuous" initial="calculated">
      <Real derivative="28" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vel_e)" valueReference="45" description="Derivative of x_vel_e" causality="local" variability="continuous" initial="calculated">
      <Real derivative="29" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vel_d)" valueReference="46" description="Derivative of x_vel_d" causality="local" variability="continuous" initial="calculated">
      <Real derivative="30" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_q_w)" valueReference="47" description="Derivative of x_q_w" causality="local" variability="continuous" initial="calculated">
      <Real derivative="31" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_q_x)" valueReference="48" description="Derivative of x_q_x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="32" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_q_y)" valueReference="49" description="Derivative of x_q_y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="33" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_q_z)" valueReference="50" description="Derivative of x_q_z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="34" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_rate_p)" valueReference="51" description="Derivative of x_rate_p" causality="local" variability="continuous" initial="calculated">
      <Real derivative="35" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_rate_q)" valueReference="52" description="Derivative of x_rate_q" causality="local" variability="continuous" initial="calculated">
      <Real derivative="36" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_rate_r)" valueReference="53" description="Derivative of x_rate_r" causality="local" variability="continuous" initial="calculated">
      <Real derivative="37" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_motor_1)" valueReference="54" description="Derivative of x_motor_1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="38" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_motor_2)" valueReference="55" description="Derivative of x_motor_2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="39" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_motor_3)" valueReference="56" description="Derivative of x_motor_3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="40" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_motor_4)" valueReference="57" description="Derivative of x_motor_4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="41" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="58" description="Vehicle mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-9" start="2.7"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_xx" valueReference="59" description="Moment of inertia about the body x (forward) axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_yy" valueReference="60" description="Moment of inertia about the body y (right) axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_zz" valueReference="61" description="Moment of inertia about the body z (down) axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="62" description="Gravitational acceleration (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="arm_length" valueReference="63" description="Distance from the centre to each rotor; the arms are at +-45 degrees from forward" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-9" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="k_thrust" valueReference="64" description="Rotor thrust coefficient k_f: thrust = k_f * speed^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="0.0" start="1.655e-5"/>
    </ScalarVariable>
    <ScalarVariable name="k_torque" valueReference="65" description="Rotor reaction torque coefficient k_m: torque = k_m * speed^2 about the body z axis, positive (yaw right) for a rotor spinning counterclockwise seen from above" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" start="2.65e-7"/>
    </ScalarVariable>
    <ScalarVariable name="motor_tau" valueReference="66" description="Motor time constant of the first-order lag toward the commanded speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed_min" valueReference="67" description="Motor speed at 1000 us (0: the motor stops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed_max" valueReference="68" description="Motor speed at 2000 us" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_period" valueReference="69" description="Sample-and-hold period of every output, from the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="cs_max_step" valueReference="70" description="Largest RK4 step of the Co-Simulation interface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1.0" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="init_pos_n" valueReference="71" description="Initial position north" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="init_pos_e" valueReference="72" description="Initial position east" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="init_pos_d" valueReference="73" description="Initial position down (0: landed on the ground; negative: in the air)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" max="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="init_roll" valueReference="74" description="Initial roll (ZYX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-3.2" max="3.2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="init_pitch" valueReference="75" description="Initial pitch (ZYX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.58" max="1.58" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="init_yaw" valueReference="76" description="Initial yaw from north (ZYX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-7.0" max="7.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="6" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="7" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="8" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="9" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="10" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="11" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="12" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="13" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="14" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="15" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="16" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="17" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="18" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="19" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="20" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="21" dependencies="1 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="22" dependencies="2 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="23" dependencies="3 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="24" dependencies="4 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41"/>
    </Outputs>
    <Derivatives>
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
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="6" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="7" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="8" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="9" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="10" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="11" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="12" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="13" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="14" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="15" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="16" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="17" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="18" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="19" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="20" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="21" dependencies="1 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="22" dependencies="2 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="23" dependencies="3 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="24" dependencies="4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="25" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="26" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="27" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="28" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="29" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="30" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="31" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="32" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="33" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="34" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="35" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="36" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="37" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="38" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="39" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="40" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="41" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="42" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="43" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="44" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="45" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="46" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="47" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="48" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="49" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="50" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="51" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="52" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="53" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="54" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="55" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="56" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="57" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
      <Unknown index="58" dependencies="1 2 3 4 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
