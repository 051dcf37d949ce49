<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NdoSmcController" guid="{cb6ea497-8307-8722-dc1e-87a4cb430392}" description="Nonlinear disturbance observer based sliding mode controller of a quadrotor&apos;s attitude and altitude: nominal-model SMC, gain-scheduled SMC tracking the nominal model, and the disturbance observer (Maqsood and Qu)" author="The ndosmc developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="ndosmc build.rs" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="NdoSmcController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
  <TypeDefinitions>
    <SimpleType name="Mode" description="Which control law drives the plant (the controller FMU&apos;s `mode` parameter).">
      <Enumeration>
        <Item name="traditional_smc" value="0" description="Eq. 13 applied directly to the measured plant (no nominal model, no observer), with the robust reaching law lambda*s + K(x)*sgn(s): the baseline of Remark 3, whose steady error is about d/c."/>
        <Item name="gain_scheduled_smc" value="1" description="The actual-system SMC tracking the nominal model with d_hat = 0."/>
        <Item name="ndosmc" value="2" description="The actual-system SMC with the disturbance observer (the paper&apos;s NDOSMC)."/>
        <Item name="pid" value="3" description="The baseline users would pick instead: a PX4-style cascade (angle and altitude PI over a rate PID with feed-forward, `crate::control::cascade`), with the same measurement stage, reference shaper, prediction and actuator stage."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SwitchingLaw" description="Realisation of sgn in both the nominal and the actual-system law.">
      <Enumeration>
        <Item name="sign" value="0" description="The paper&apos;s sgn(sigma); chatters when the output is held over a sampling step."/>
        <Item name="boundary_layer" value="1" description="The boundary layer sat(sigma/width): linear inside |sigma| &lt; width, sgn outside. A width &lt;= 0 falls back to the sign function."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="AttitudeInput" description="Which inputs give the attitude (the `attitude_input` parameter).">
      <Enumeration>
        <Item name="euler" value="0" description="The Euler angles `phi`, `theta`, `psi` (ZYX)."/>
        <Item name="quaternion" value="1" description="The unit quaternion `quat_w, quat_x, quat_y, quat_z` of the body frame in the world frame (`frame` says which: z up/FLU or NED/FRD)."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RateInput" description="Which inputs give the angular velocity (the `rate_input` parameter).">
      <Enumeration>
        <Item name="euler_rates" value="0" description="The Euler-angle rates `dphi`, `dtheta`, `dpsi`."/>
        <Item name="body_rates" value="1" description="The body rates `body_rate_x, body_rate_y, body_rate_z` (a gyro), turned into Euler-angle rates with the exact kinematics."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="VelocityInput" description="Which inputs give the vertical velocity (the `velocity_input` parameter).">
      <Enumeration>
        <Item name="vertical" value="0" description="The world vertical velocity `dz`."/>
        <Item name="body" value="1" description="The velocity in body axes `body_velocity_x, body_velocity_y, body_velocity_z`, turned into the world vertical velocity with the attitude."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="OutputTiming" description="When the controller&apos;s output takes in the measurement (the `output_timing` parameter).">
      <Enumeration>
        <Item name="predicted" value="0" description="The output of a communication point is computed at the end of the step that leads to it, from the sample taken in at the step&apos;s start, predicted over the step with the command that was applied: the outputs do not depend on the inputs set since (no direct feedthrough), so every master order (Gauss-Seidel, Jacobi) gives the same loop, and the controller always knows what was applied."/>
        <Item name="feedthrough" value="1" description="The output depends directly on the inputs set at the same communication point (direct feedthrough): no delay in a Gauss-Seidel master that sets the measurement before it reads the command; a Jacobi master applies a command computed from the previous sample. The paper&apos;s preset."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Frame" description="The axes of the measured outputs.">
      <Enumeration>
        <Item name="z_up" value="0" description="The paper&apos;s: world x forward, y left, z up; body forward-left-up."/>
        <Item name="ned" value="1" description="World north-east-down, body forward-right-down (the 180 degree rotation about x of both)."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Actuation" description="What the inputs of the plant are.">
      <Enumeration>
        <Item name="generalized" value="0" description="The paper&apos;s generalised inputs U1..U4 (moments l*U1..l*U3, thrust U4), no limits."/>
        <Item name="thrust" value="1" description="rotor_cmd is each rotor&apos;s thrust (N)."/>
        <Item name="rotor_speed" value="2" description="rotor_cmd is each rotor&apos;s speed (rad/s)."/>
        <Item name="throttle" value="3" description="rotor_cmd is a normalised throttle in [0, 1], linear in rotor speed."/>
        <Item name="pwm_linear_in_speed" value="4" description="rotor_cmd is a PWM pulse width (us) in [pwm_min, pwm_max], linear in rotor speed."/>
        <Item name="pwm_linear_in_thrust" value="5" description="rotor_cmd is a PWM pulse width (us) in [pwm_min, pwm_max], linear in thrust."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MomentModel" description="How the actuator stage turns the law&apos;s roll, pitch and yaw inputs into body moments (the `moment_model` parameter).">
      <Enumeration>
        <Item name="small_angle" value="0" description="Eq. 6&apos;s moments `l*U1..l*U3`: exact for the paper&apos;s model, small-angle and decoupled for a rigid body."/>
        <Item name="rigid_body" value="1" description="The moments that give a rigid body the Euler-angle accelerations eq. 6 predicts for U, from the exact ZYX kinematics at the state the law used (`crate::control::moments`); the applied moments are mapped back to the U the observer and the prediction see. Refused at gimbal lock."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ArmLayout" description="Where the arms point.">
      <Enumeration>
        <Item name="plus" value="0" description="Arms along the body axes: 1 front, 2 left, 3 back, 4 right (the paper&apos;s)."/>
        <Item name="x" value="1" description="Arms at 45 degrees: 1 front-left, 2 back-left, 3 back-right, 4 front-right."/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages reported with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages reported with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages reported with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages reported with status fmi2Fatal"/>
    <Category name="logEvents" description="Initialization, disturbance onset and other events"/>
    <Category name="logAll" description="Every call of an fmi2 function, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="phi" valueReference="0" description="Measured roll angle (connect to the plant output phi)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dphi" valueReference="1" description="Measured roll rate state (connect to the plant output dphi)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="2" description="Measured pitch angle (connect to the plant output theta)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta" valueReference="3" description="Measured pitch rate state (connect to the plant output dtheta)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="4" description="Measured yaw angle (connect to the plant output psi)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dpsi" valueReference="5" description="Measured yaw rate state (connect to the plant output dpsi)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="6" description="Measured altitude (connect to the plant output z)" causality="input" variability="continuous">
      <Real unit="m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dz" valueReference="7" description="Measured vertical velocity state (connect to the plant output dz)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_w" valueReference="8" description="Attitude quaternion, scalar part (attitude_input = quaternion; body frame in the world frame of `frame`)" causality="input" variability="continuous">
      <Real unit="1" min="-2.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_x" valueReference="9" description="Attitude quaternion, x part (attitude_input = quaternion)" causality="input" variability="continuous">
      <Real unit="1" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_y" valueReference="10" description="Attitude quaternion, y part (attitude_input = quaternion)" causality="input" variability="continuous">
      <Real unit="1" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_z" valueReference="11" description="Attitude quaternion, z part (attitude_input = quaternion)" causality="input" variability="continuous">
      <Real unit="1" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_rate_x" valueReference="12" description="Body rate about body x (a gyro; rate_input = body_rates)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_rate_y" valueReference="13" description="Body rate about body y (rate_input = body_rates)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_rate_z" valueReference="14" description="Body rate about body z (rate_input = body_rates)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_velocity_x" valueReference="15" description="Velocity along body x (velocity_input = body)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_velocity_y" valueReference="16" description="Velocity along body y (velocity_input = body)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_velocity_z" valueReference="17" description="Velocity along body z (velocity_input = body)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_ext" valueReference="18" description="External roll reference (used when use_external_reference = true)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_ext_d" valueReference="19" description="First derivative of the external roll reference" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_ext_dd" valueReference="20" description="Second derivative of the external roll reference" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_ext" valueReference="21" description="External pitch reference (used when use_external_reference = true)" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_ext_d" valueReference="22" description="First derivative of the external pitch reference" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_ext_dd" valueReference="23" description="Second derivative of the external pitch reference" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_ext" valueReference="24" description="External yaw reference (used when use_external_reference = true)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_ext_d" valueReference="25" description="First derivative of the external yaw reference" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_ext_dd" valueReference="26" description="Second derivative of the external yaw reference" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref_ext" valueReference="27" description="External altitude reference (used when use_external_reference = true)" causality="input" variability="continuous">
      <Real unit="m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref_ext_d" valueReference="28" description="First derivative of the external altitude reference" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref_ext_dd" valueReference="29" description="Second derivative of the external altitude reference" causality="input" variability="continuous">
      <Real unit="m/s2" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="U1" valueReference="30" description="Control input: U1..U3 roll, pitch and yaw (moments l*U: the applied body moments over l), U4 total thrust (roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="U2" valueReference="31" description="Control input: U1..U3 roll, pitch and yaw (moments l*U: the applied body moments over l), U4 total thrust (pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="U3" valueReference="32" description="Control input: U1..U3 roll, pitch and yaw (moments l*U: the applied body moments over l), U4 total thrust (yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="U4" valueReference="33" description="Control input: U1..U3 roll, pitch and yaw (moments l*U: the applied body moments over l), U4 total thrust (total thrust)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_hat1" valueReference="34" description="Observer estimate of the mismatched disturbance d (with estimate_lead led over its age: the value the law uses) (roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="d_hat2" valueReference="35" description="Observer estimate of the mismatched disturbance d (with estimate_lead led over its age: the value the law uses) (pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="d_hat3" valueReference="36" description="Observer estimate of the mismatched disturbance d (with estimate_lead led over its age: the value the law uses) (yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="d_hat4" valueReference="37" description="Observer estimate of the mismatched disturbance d (with estimate_lead led over its age: the value the law uses) (altitude)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref" valueReference="38" description="Roll reference in use" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="39" description="Pitch reference in use" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref" valueReference="40" description="Yaw reference in use" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref" valueReference="41" description="Altitude reference in use" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi_n" valueReference="42" description="Nominal model: roll angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dphi_n" valueReference="43" description="Nominal model: roll rate state" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_n" valueReference="44" description="Nominal model: pitch angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_n" valueReference="45" description="Nominal model: pitch rate state" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="psi_n" valueReference="46" description="Nominal model: yaw angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dpsi_n" valueReference="47" description="Nominal model: yaw rate state" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="z_n" valueReference="48" description="Nominal model: altitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dz_n" valueReference="49" description="Nominal model: vertical velocity state" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="s1" valueReference="50" description="Nominal sliding variable s = c*e + e&apos; (roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="s2" valueReference="51" description="Nominal sliding variable s = c*e + e&apos; (pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="s3" valueReference="52" description="Nominal sliding variable s = c*e + e&apos; (yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="s4" valueReference="53" description="Nominal sliding variable s = c*e + e&apos; (altitude)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta1" valueReference="54" description="Actual-system sliding variable delta (traditional SMC: its surface on the plant) (roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta2" valueReference="55" description="Actual-system sliding variable delta (traditional SMC: its surface on the plant) (pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta3" valueReference="56" description="Actual-system sliding variable delta (traditional SMC: its surface on the plant) (yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta4" valueReference="57" description="Actual-system sliding variable delta (traditional SMC: its surface on the plant) (altitude)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="switching_gain1" valueReference="58" description="Scheduled switching gain K(x) of the actual-system SMC (roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="switching_gain2" valueReference="59" description="Scheduled switching gain K(x) of the actual-system SMC (pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="switching_gain3" valueReference="60" description="Scheduled switching gain K(x) of the actual-system SMC (yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="switching_gain4" valueReference="61" description="Scheduled switching gain K(x) of the actual-system SMC (altitude)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_cmd1" valueReference="62" description="Rotor commands of the applied control, in the unit actuation says (thrust N, speed rad/s, throttle 1 or PWM us), within the rotors&apos; limits; 0 with generalised outputs (rotor 1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="rotor_cmd2" valueReference="63" description="Rotor commands of the applied control, in the unit actuation says (thrust N, speed rad/s, throttle 1 or PWM us), within the rotors&apos; limits; 0 with generalised outputs (rotor 2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="rotor_cmd3" valueReference="64" description="Rotor commands of the applied control, in the unit actuation says (thrust N, speed rad/s, throttle 1 or PWM us), within the rotors&apos; limits; 0 with generalised outputs (rotor 3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="rotor_cmd4" valueReference="65" description="Rotor commands of the applied control, in the unit actuation says (thrust N, speed rad/s, throttle 1 or PWM us), within the rotors&apos; limits; 0 with generalised outputs (rotor 4)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="66" description="Collective thrust applied" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="latency_estimate" valueReference="67" description="The measurement&apos;s latency as the response to the applied commands tells it: measurement_delay plus the number of sample intervals (0-3) by which the delayed commands&apos; changes best correlate with the measured accelerations&apos; changes; measurement_delay until the evidence is clear (predicted over with plant_identification)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="input_gain_estimate1" valueReference="68" description="Input gain of the plant relative to the nominal airframe&apos;s (the nominal inertia over the plant&apos;s), as the response to the applied commands at latency_estimate tells it, within 0.25-4; 1 until the latency is identified (used in the law with plant_identification) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.25" max="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="input_gain_estimate2" valueReference="69" description="Input gain of the plant relative to the nominal airframe&apos;s (the nominal inertia over the plant&apos;s), as the response to the applied commands at latency_estimate tells it, within 0.25-4; 1 until the latency is identified (used in the law with plant_identification) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.25" max="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="input_gain_estimate3" valueReference="70" description="Input gain of the plant relative to the nominal airframe&apos;s (the nominal inertia over the plant&apos;s), as the response to the applied commands at latency_estimate tells it, within 0.25-4; 1 until the latency is identified (used in the law with plant_identification) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.25" max="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="moment1" valueReference="71" description="Body moments applied: l*U1..l*U3 with moment_model = small_angle, the rigid body&apos;s exact moments with rigid_body (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment2" valueReference="72" description="Body moments applied: l*U1..l*U3 with moment_model = small_angle, the rigid body&apos;s exact moments with rigid_body (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment3" valueReference="73" description="Body moments applied: l*U1..l*U3 with moment_model = small_angle, the rigid body&apos;s exact moments with rigid_body (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="74" description="Control law" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Mode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="switching" valueReference="75" description="Realisation of sgn" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SwitchingLaw" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_input" valueReference="76" description="Which inputs give the attitude: the Euler angles phi, theta, psi or the quaternion quat_w..quat_z" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="AttitudeInput" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rate_input" valueReference="77" description="Which inputs give the angular velocity: the Euler-angle rates dphi, dtheta, dpsi or the body rates body_rate_x..z (turned into Euler-angle rates exactly)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RateInput" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_input" valueReference="78" description="Which inputs give the vertical velocity: dz (world) or body_velocity_x..z" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="VelocityInput" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="use_external_reference" valueReference="79" description="Track the reference inputs *_ref_ext instead of the paper&apos;s reference" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="reference_shaper" valueReference="80" description="Shape the reference from the vehicle&apos;s initial state within the shaper&apos;s rate and acceleration limits (step set-points settle without overshoot); false: the paper&apos;s law, which tracks the raw reference" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_frequency1" valueReference="81" description="Shaper speed w: the shaped reference settles critically damped at 2w (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_frequency2" valueReference="82" description="Shaper speed w: the shaped reference settles critically damped at 2w (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_frequency3" valueReference="83" description="Shaper speed w: the shaped reference settles critically damped at 2w (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_frequency4" valueReference="84" description="Shaper speed w: the shaped reference settles critically damped at 2w (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="2.75"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_rate_max1" valueReference="85" description="Largest rate of the shaped reference (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_rate_max2" valueReference="86" description="Largest rate of the shaped reference (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_rate_max3" valueReference="87" description="Largest rate of the shaped reference (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_rate_max4" valueReference="88" description="Largest rate of the shaped reference (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-12" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_accel_max1" valueReference="89" description="Largest acceleration of the shaped reference (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="1e-12" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_accel_max2" valueReference="90" description="Largest acceleration of the shaped reference (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="1e-12" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_accel_max3" valueReference="91" description="Largest acceleration of the shaped reference (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="1e-12" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_accel_max4" valueReference="92" description="Largest acceleration of the shaped reference (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1e-12" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="predict_stale_samples" valueReference="93" description="When the measurement is older than the controller time (Jacobi masters), predict it forward by its age" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="plant_identification" valueReference="94" description="Use what the response to the applied commands shows of the plant (latency_estimate, input_gain_estimate): the latency in the prediction and the matched observer, the roll, pitch and yaw input gains in the law too, and once the latency is named a faster roll, pitch and yaw loop where the sensor noise allows (NDOSMC; docs/CONTROLLER.md, &quot;Plant identification and estimate lead&quot;)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="estimate_lead" valueReference="95" description="Lead d_hat and the altitude&apos;s matched estimate by their filtered rates over how old they are (NDOSMC)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="output_timing" valueReference="96" description="When the output takes in the measured inputs: predicted (computed in the step that leads to the communication point from the sample set before it, predicted over the step with the applied command; the same in every master order) or feedthrough (from the inputs set at the same point; for Gauss-Seidel masters)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="OutputTiming" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measurement_delay" valueReference="97" description="Known age of the measured inputs when they are set (the plant&apos;s sensor latency), over which they are predicted too; 0 if unknown (never needed for stability)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="0.1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="latency_margin" valueReference="98" description="Samples of measurement latency the actual-system gains are limited for without knowing of them (the loop-bandwidth rule, docs/CONTROLLER.md); 0 if the plant has none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="100.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="matched_observer_gain" valueReference="99" description="Gain of the matched-disturbance observer (mode ndosmc): the rate acceleration the nominal model misses with the applied command (mass and inertia mismatch, a weak rotor), filtered and cancelled in the law; limited to half the loop bandwidth (0: off, the paper&apos;s law)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_rate_limit" valueReference="100" description="The most sensor noise the disturbance estimate and the surface&apos;s position term may carry, per channel: the observer gain is limited to it over the position noise the observer estimates, the loop&apos;s bandwidth to three times that, and the motor lead of the collective thrust is lengthened with the height&apos;s noise (0: off, the paper&apos;s law)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="c1" valueReference="101" description="Surface slope c of s = c*e + e&apos; and delta = c*zeta + zeta&apos; (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="c2" valueReference="102" description="Surface slope c of s = c*e + e&apos; and delta = c*zeta + zeta&apos; (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="c3" valueReference="103" description="Surface slope c of s = c*e + e&apos; and delta = c*zeta + zeta&apos; (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="c4" valueReference="104" description="Surface slope c of s = c*e + e&apos; and delta = c*zeta + zeta&apos; (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="k1" valueReference="105" description="Proportional reaching gain k of the nominal SMC, eq. 13 (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="k2" valueReference="106" description="Proportional reaching gain k of the nominal SMC, eq. 13 (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="k3" valueReference="107" description="Proportional reaching gain k of the nominal SMC, eq. 13 (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="k4" valueReference="108" description="Proportional reaching gain k of the nominal SMC, eq. 13 (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-12" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta1" valueReference="109" description="Switching gain eta of the nominal SMC, eq. 13 (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta2" valueReference="110" description="Switching gain eta of the nominal SMC, eq. 13 (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta3" valueReference="111" description="Switching gain eta of the nominal SMC, eq. 13 (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="1.8"/>
    </ScalarVariable>
    <ScalarVariable name="eta4" valueReference="112" description="Switching gain eta of the nominal SMC, eq. 13 (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda1" valueReference="113" description="Linear gain on delta of the actual-system SMC (the paper&apos;s eta*delta in eq. 21) (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda2" valueReference="114" description="Linear gain on delta of the actual-system SMC (the paper&apos;s eta*delta in eq. 21) (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda3" valueReference="115" description="Linear gain on delta of the actual-system SMC (the paper&apos;s eta*delta in eq. 21) (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda4" valueReference="116" description="Linear gain on delta of the actual-system SMC (the paper&apos;s eta*delta in eq. 21) (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="h1" valueReference="117" description="Observer gain h, eq. 24-25 (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="h2" valueReference="118" description="Observer gain h, eq. 24-25 (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="h3" valueReference="119" description="Observer gain h, eq. 24-25 (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="h4" valueReference="120" description="Observer gain h, eq. 24-25 (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boundary1" valueReference="121" description="Boundary-layer width on delta (switching = boundary_layer) (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="boundary2" valueReference="122" description="Boundary-layer width on delta (switching = boundary_layer) (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="boundary3" valueReference="123" description="Boundary-layer width on delta (switching = boundary_layer) (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="boundary4" valueReference="124" description="Boundary-layer width on delta (switching = boundary_layer) (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="nominal_boundary1" valueReference="125" description="Boundary-layer width on the nominal s (switching = boundary_layer) (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="nominal_boundary2" valueReference="126" description="Boundary-layer width on the nominal s (switching = boundary_layer) (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="nominal_boundary3" valueReference="127" description="Boundary-layer width on the nominal s (switching = boundary_layer) (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="nominal_boundary4" valueReference="128" description="Boundary-layer width on the nominal s (switching = boundary_layer) (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="max_switching_slope1" valueReference="129" description="Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_switching_slope2" valueReference="130" description="Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_switching_slope3" valueReference="131" description="Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_switching_slope4" valueReference="132" description="Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="rho1" valueReference="133" description="Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="rho2" valueReference="134" description="Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="rho3" valueReference="135" description="Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="rho4" valueReference="136" description="Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="observer_error_bound1" valueReference="137" description="Bound of the observer error |d - d_hat| for the gain scheduling (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="observer_error_bound2" valueReference="138" description="Bound of the observer error |d - d_hat| for the gain scheduling (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="observer_error_bound3" valueReference="139" description="Bound of the observer error |d - d_hat| for the gain scheduling (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="observer_error_bound4" valueReference="140" description="Bound of the observer error |d - d_hat| for the gain scheduling (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mismatched_bound1" valueReference="141" description="Bound d* of the mismatched disturbance (gain scheduling without observer) (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="mismatched_bound2" valueReference="142" description="Bound d* of the mismatched disturbance (gain scheduling without observer) (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="mismatched_bound3" valueReference="143" description="Bound d* of the mismatched disturbance (gain scheduling without observer) (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="mismatched_bound4" valueReference="144" description="Bound d* of the mismatched disturbance (gain scheduling without observer) (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="matched_bound1" valueReference="145" description="Bound D* of the matched disturbance for the gain scheduling (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="matched_bound2" valueReference="146" description="Bound D* of the matched disturbance for the gain scheduling (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="matched_bound3" valueReference="147" description="Bound D* of the matched disturbance for the gain scheduling (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="matched_bound4" valueReference="148" description="Bound D* of the matched disturbance for the gain scheduling (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon1" valueReference="149" description="Margin epsilon added to the scheduled gain K(x) (roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon2" valueReference="150" description="Margin epsilon added to the scheduled gain K(x) (pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon3" valueReference="151" description="Margin epsilon added to the scheduled gain K(x) (yaw)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon4" valueReference="152" description="Margin epsilon added to the scheduled gain K(x) (altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="153" description="Nominal mass of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-12" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="154" description="Gravitational acceleration of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="Jr" valueReference="155" description="Nominal rotor inertia of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="6.5e-7"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx" valueReference="156" description="Nominal moment of inertia about x of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" start="0.00025"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy" valueReference="157" description="Nominal moment of inertia about y of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" start="0.000232"/>
    </ScalarVariable>
    <ScalarVariable name="Izz" valueReference="158" description="Nominal moment of inertia about z of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" start="0.000373"/>
    </ScalarVariable>
    <ScalarVariable name="l" valueReference="159" description="Nominal arm length of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-12" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="omega_r" valueReference="160" description="Relative rotor speed assumed by the nominal model of the controller&apos;s model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="frame" valueReference="161" description="Axes of the measured inputs and of the external reference: the paper&apos;s z up, or NED/FRD (pitch, yaw, z and their rates change sign); the control outputs are in the plant&apos;s input convention either way, the internal signals (references in use, nominal model) in z up" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Frame" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="actuation" valueReference="162" description="What the outputs drive: the paper&apos;s generalised U1..U4 only, or rotor commands of one kind too (U1..U4 are then the applied, saturated control)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Actuation" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="moment_model" valueReference="163" description="How the actuator stage turns the law&apos;s U1..U3 into body moments: small_angle, eq. 6&apos;s l*U (exact for the paper&apos;s model); rigid_body, the moments that give a rigid body the Euler-angle accelerations eq. 6 predicts for U, from the exact ZYX kinematics at the state the law used (refused within 0.06 degrees of 90 degrees pitch); the applied moments are mapped back to the U the observer and the prediction see" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MomentModel" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="layout" valueReference="164" description="Arm layout of the actuator stage (the plant&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ArmLayout" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_arm1" valueReference="165" description="Arm (1..4, see layout) that each rotor sits on (rotor 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_arm2" valueReference="166" description="Arm (1..4, see layout) that each rotor sits on (rotor 2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_arm3" valueReference="167" description="Arm (1..4, see layout) that each rotor sits on (rotor 3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_arm4" valueReference="168" description="Arm (1..4, see layout) that each rotor sits on (rotor 4)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin1" valueReference="169" description="Spin direction of each rotor seen from above: 1 counterclockwise, -1 clockwise (rotor 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin2" valueReference="170" description="Spin direction of each rotor seen from above: 1 counterclockwise, -1 clockwise (rotor 2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin3" valueReference="171" description="Spin direction of each rotor seen from above: 1 counterclockwise, -1 clockwise (rotor 3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin4" valueReference="172" description="Spin direction of each rotor seen from above: 1 counterclockwise, -1 clockwise (rotor 4)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_factor" valueReference="173" description="Rotor thrust factor b (thrust = b*w^2), Table 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="1e-12" start="3.13e-5"/>
    </ScalarVariable>
    <ScalarVariable name="drag_factor" valueReference="174" description="Rotor drag factor d (yaw torque = d*w^2), Table 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="1e-12" start="7.5e-7"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_min" valueReference="175" description="Lowest rotor speed (zero throttle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_max" valueReference="176" description="Highest rotor speed (full throttle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="pwm_min" valueReference="177" description="PWM pulse width of zero throttle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="us" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pwm_max" valueReference="178" description="PWM pulse width of full throttle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="us" min="0.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_tau_up" valueReference="179" description="Motor time constant while speeding up, as the plant&apos;s (0: ideal motor); the law estimates the rotor speeds with it and limits its gains for it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_tau_down" valueReference="180" description="Motor time constant while slowing down, as the plant&apos;s (0: ideal motor)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_tau_target" valueReference="181" description="Time constant the actuator stage makes the motors respond with, commanding ahead of the motor model within the speed limits (0 or at least the motors&apos; own: no lead)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_floor" valueReference="182" description="Least collective thrust in flight with rotor-level actuation, as a fraction of the vehicle&apos;s weight (the controller&apos;s estimate): keeps roll, pitch and yaw authority when the altitude channel asks for no thrust (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.9" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="sampled_gain_limit" valueReference="183" description="Largest (lambda + K/width)*T for a communication step T; above it both gains are scaled down so that the sampled loop stays stable (0: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="mode_as_integer" valueReference="74" description="Integer alias of the Enumeration parameter mode (same value reference; 0 traditional_smc, 1 gain_scheduled_smc, 2 ndosmc, 3 pid) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set mode itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="switching_as_integer" valueReference="75" description="Integer alias of the Enumeration parameter switching (same value reference; 0 sign, 1 boundary_layer) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set switching itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_input_as_integer" valueReference="76" description="Integer alias of the Enumeration parameter attitude_input (same value reference; 0 euler, 1 quaternion) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set attitude_input itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="rate_input_as_integer" valueReference="77" description="Integer alias of the Enumeration parameter rate_input (same value reference; 0 euler_rates, 1 body_rates) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set rate_input itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_input_as_integer" valueReference="78" description="Integer alias of the Enumeration parameter velocity_input (same value reference; 0 vertical, 1 body) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set velocity_input itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="output_timing_as_integer" valueReference="96" description="Integer alias of the Enumeration parameter output_timing (same value reference; 0 predicted, 1 feedthrough) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set output_timing itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="frame_as_integer" valueReference="161" description="Integer alias of the Enumeration parameter frame (same value reference; 0 z_up, 1 ned) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set frame itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="actuation_as_integer" valueReference="162" description="Integer alias of the Enumeration parameter actuation (same value reference; 0 generalized, 1 thrust, 2 rotor_speed, 3 throttle, 4 pwm_linear_in_speed, 5 pwm_linear_in_thrust) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set actuation itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="moment_model_as_integer" valueReference="163" description="Integer alias of the Enumeration parameter moment_model (same value reference; 0 small_angle, 1 rigid_body) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set moment_model itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="layout_as_integer" valueReference="164" description="Integer alias of the Enumeration parameter layout (same value reference; 0 plus, 1 x) for masters that do not support FMI Enumerations, such as libcosim 0.0.6; elsewhere set layout itself" causality="local" variability="fixed" initial="calculated">
      <Integer min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="39" dependencies="19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="40" dependencies="19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="41" dependencies="19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="42" dependencies="19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="39" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="40" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="41" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="42" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
