<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RPController" guid="{f8fafe1a-214d-a75a-4a1b-e9a954a0b8cb}" description="Vibration controller of the RP arm: a discrete state-space system sampled every T_s, from the plant&apos;s sensors to the servo&apos;s added q current" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RPController" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI call, with its arguments"/>
    <Category name="logSolver" description="Integrator statistics after each step"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="controller.T_s" valueReference="1" description="Sample time: the inputs are sampled and the outputs change every T_s (the matrices are designed for it)" causality="local" variability="constant">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="controller.u_max" valueReference="2" description="Output limit: each output is held within +-u_max (the drive&apos;s current limit)" causality="parameter" variability="fixed">
      <Real unit="A" start="10"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="arm.strain_root" valueReference="100" description="Measured signal 1: connect the plant&apos;s output arm.strain_root" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="servo.i_q_ff" valueReference="200" description="Controller output 1 (u = C x, within +-u_max): connect to the plant&apos;s input servo.i_q_ff" causality="output" variability="discrete">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="controller.A[1,1]" valueReference="1000" description="A[1,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.2751750533831806"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="controller.A[1,2]" valueReference="1001" description="A[1,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.8118871904441217"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="controller.A[1,3]" valueReference="1002" description="A[1,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.9083808070458488"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="controller.A[1,4]" valueReference="1003" description="A[1,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="1.8533539860433563"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="controller.A[1,5]" valueReference="1004" description="A[1,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-2.135177416300883"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="controller.A[1,6]" valueReference="1005" description="A[1,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-2.173209001487362"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="controller.A[1,7]" valueReference="1006" description="A[1,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.3072435167404666"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="controller.A[1,8]" valueReference="1007" description="A[1,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.616891869598648"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="controller.A[1,9]" valueReference="1008" description="A[1,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="1.0351927596331063"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="controller.A[1,10]" valueReference="1009" description="A[1,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.0213826750165822"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="controller.A[1,11]" valueReference="1010" description="A[1,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.7249702739211502"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="controller.A[1,12]" valueReference="1011" description="A[1,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.651921203314398"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="controller.A[1,13]" valueReference="1012" description="A[1,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="controller.A[1,14]" valueReference="1013" description="A[1,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="controller.A[1,15]" valueReference="1014" description="A[1,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.000010098426786685766"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="controller.A[1,16]" valueReference="1015" description="A[1,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="controller.A[1,17]" valueReference="1016" description="A[1,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="controller.A[1,18]" valueReference="1017" description="A[1,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="controller.A[2,1]" valueReference="1018" description="A[2,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.11084388308920302"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="controller.A[2,2]" valueReference="1019" description="A[2,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="1.0194037872742558"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="controller.A[2,3]" valueReference="1020" description="A[2,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.06390719872794354"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="controller.A[2,4]" valueReference="1021" description="A[2,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.06179916289816743"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="controller.A[2,5]" valueReference="1022" description="A[2,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.07067176157237609"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="controller.A[2,6]" valueReference="1023" description="A[2,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.07218840953296293"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="controller.A[2,7]" valueReference="1024" description="A[2,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.010810181835347066"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="controller.A[2,8]" valueReference="1025" description="A[2,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.02044051807257296"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="controller.A[2,9]" valueReference="1026" description="A[2,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.03442820294903732"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="controller.A[2,10]" valueReference="1027" description="A[2,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.03351115539674699"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="controller.A[2,11]" valueReference="1028" description="A[2,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0238944483079193"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="controller.A[2,12]" valueReference="1029" description="A[2,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.021648803963416105"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="controller.A[2,13]" valueReference="1030" description="A[2,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="controller.A[2,14]" valueReference="1031" description="A[2,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="controller.A[2,15]" valueReference="1032" description="A[2,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.000020379873833034424"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="controller.A[2,16]" valueReference="1033" description="A[2,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="controller.A[2,17]" valueReference="1034" description="A[2,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="controller.A[2,18]" valueReference="1035" description="A[2,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="controller.A[3,1]" valueReference="1036" description="A[3,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.1815086241581252"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="controller.A[3,2]" valueReference="1037" description="A[3,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.18379870509866408"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="controller.A[3,3]" valueReference="1038" description="A[3,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.33413695304857444"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="controller.A[3,4]" valueReference="1039" description="A[3,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="1.0348245103020512"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="controller.A[3,5]" valueReference="1040" description="A[3,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.5393467333517574"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="controller.A[3,6]" valueReference="1041" description="A[3,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.5476245807131501"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="controller.A[3,7]" valueReference="1042" description="A[3,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.08787908834533498"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="controller.A[3,8]" valueReference="1043" description="A[3,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.1557925975380375"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="controller.A[3,9]" valueReference="1044" description="A[3,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.2620824654745617"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="controller.A[3,10]" valueReference="1045" description="A[3,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.2536643988646419"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="controller.A[3,11]" valueReference="1046" description="A[3,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.18151687520570023"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="controller.A[3,12]" valueReference="1047" description="A[3,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.1648949104346141"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="controller.A[3,13]" valueReference="1048" description="A[3,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="controller.A[3,14]" valueReference="1049" description="A[3,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="controller.A[3,15]" valueReference="1050" description="A[3,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000036015061107740355"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="controller.A[3,16]" valueReference="1051" description="A[3,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="controller.A[3,17]" valueReference="1052" description="A[3,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="controller.A[3,18]" valueReference="1053" description="A[3,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="controller.A[4,1]" valueReference="1054" description="A[4,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.04243280347849629"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="controller.A[4,2]" valueReference="1055" description="A[4,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.04212422957119259"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="controller.A[4,3]" valueReference="1056" description="A[4,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.453663728435633"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="controller.A[4,4]" valueReference="1057" description="A[4,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.7087389371192596"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="controller.A[4,5]" valueReference="1058" description="A[4,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.12535956136864818"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="controller.A[4,6]" valueReference="1059" description="A[4,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.12803745009767978"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="controller.A[4,7]" valueReference="1060" description="A[4,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.03495762477777207"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="controller.A[4,8]" valueReference="1061" description="A[4,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.035120154026035695"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="controller.A[4,9]" valueReference="1062" description="A[4,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.06105925930243987"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="controller.A[4,10]" valueReference="1063" description="A[4,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.05099085933099955"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="controller.A[4,11]" valueReference="1064" description="A[4,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.03893036251706403"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="controller.A[4,12]" valueReference="1065" description="A[4,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.03827678335313438"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="controller.A[4,13]" valueReference="1066" description="A[4,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="controller.A[4,14]" valueReference="1067" description="A[4,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="controller.A[4,15]" valueReference="1068" description="A[4,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.000017636626748091883"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="controller.A[4,16]" valueReference="1069" description="A[4,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="controller.A[4,17]" valueReference="1070" description="A[4,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="controller.A[4,18]" valueReference="1071" description="A[4,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="controller.A[5,1]" valueReference="1072" description="A[5,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.03763639283355928"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="controller.A[5,2]" valueReference="1073" description="A[5,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.037237298648952095"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="controller.A[5,3]" valueReference="1074" description="A[5,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.09683695437216232"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="controller.A[5,4]" valueReference="1075" description="A[5,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.10668355724295986"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="controller.A[5,5]" valueReference="1076" description="A[5,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.3000299677376143"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="controller.A[5,6]" valueReference="1077" description="A[5,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.0649503953297814"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="controller.A[5,7]" valueReference="1078" description="A[5,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.14893548431444606"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="controller.A[5,8]" valueReference="1079" description="A[5,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.018060080449327977"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="controller.A[5,9]" valueReference="1080" description="A[5,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0504106948438144"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="controller.A[5,10]" valueReference="1081" description="A[5,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.06257785101323014"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="controller.A[5,11]" valueReference="1082" description="A[5,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0384480861725935"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="controller.A[5,12]" valueReference="1083" description="A[5,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.031790752815143264"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="controller.A[5,13]" valueReference="1084" description="A[5,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="controller.A[5,14]" valueReference="1085" description="A[5,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="controller.A[5,15]" valueReference="1086" description="A[5,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.00003521676234589729"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="controller.A[5,16]" valueReference="1087" description="A[5,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="controller.A[5,17]" valueReference="1088" description="A[5,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="controller.A[5,18]" valueReference="1089" description="A[5,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="controller.A[6,1]" valueReference="1090" description="A[6,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0982796707637959"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="controller.A[6,2]" valueReference="1091" description="A[6,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.098874766692284"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="controller.A[6,3]" valueReference="1092" description="A[6,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.25901660735602716"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="controller.A[6,4]" valueReference="1093" description="A[6,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.2532895703109876"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="controller.A[6,5]" valueReference="1094" description="A[6,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.6615748858298427"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="controller.A[6,6]" valueReference="1095" description="A[6,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.5009197916563459"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="controller.A[6,7]" valueReference="1096" description="A[6,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.08287236707285063"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="controller.A[6,8]" valueReference="1097" description="A[6,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.08795737894699653"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="controller.A[6,9]" valueReference="1098" description="A[6,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.12816414860019731"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="controller.A[6,10]" valueReference="1099" description="A[6,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.17333417482653143"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="controller.A[6,11]" valueReference="1100" description="A[6,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.11668647411014922"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="controller.A[6,12]" valueReference="1101" description="A[6,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0898313980260185"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="controller.A[6,13]" valueReference="1102" description="A[6,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="controller.A[6,14]" valueReference="1103" description="A[6,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="controller.A[6,15]" valueReference="1104" description="A[6,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000005079590301075163"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="controller.A[6,16]" valueReference="1105" description="A[6,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="controller.A[6,17]" valueReference="1106" description="A[6,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="controller.A[6,18]" valueReference="1107" description="A[6,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="controller.A[7,1]" valueReference="1108" description="A[7,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0035564989796045793"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="controller.A[7,2]" valueReference="1109" description="A[7,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0034280174292956106"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="controller.A[7,3]" valueReference="1110" description="A[7,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0009417392003312432"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="controller.A[7,4]" valueReference="1111" description="A[7,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.010691548551517703"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="controller.A[7,5]" valueReference="1112" description="A[7,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.13672362536593424"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="controller.A[7,6]" valueReference="1113" description="A[7,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.14069217552730864"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="controller.A[7,7]" valueReference="1114" description="A[7,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.905129526838192"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="controller.A[7,8]" valueReference="1115" description="A[7,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.003971132841516175"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="controller.A[7,9]" valueReference="1116" description="A[7,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.015833032626778175"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="controller.A[7,10]" valueReference="1117" description="A[7,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.11202912076655246"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="controller.A[7,11]" valueReference="1118" description="A[7,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.040132977461211465"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="controller.A[7,12]" valueReference="1119" description="A[7,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.003236616263164519"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="controller.A[7,13]" valueReference="1120" description="A[7,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="controller.A[7,14]" valueReference="1121" description="A[7,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="controller.A[7,15]" valueReference="1122" description="A[7,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0000982554984681678"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="controller.A[7,16]" valueReference="1123" description="A[7,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="controller.A[7,17]" valueReference="1124" description="A[7,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="controller.A[7,18]" valueReference="1125" description="A[7,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="controller.A[8,1]" valueReference="1126" description="A[8,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.00031370638041537555"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="controller.A[8,2]" valueReference="1127" description="A[8,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.00031260576069968286"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="controller.A[8,3]" valueReference="1128" description="A[8,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0003548616431963148"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="controller.A[8,4]" valueReference="1129" description="A[8,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0012948909746948506"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="controller.A[8,5]" valueReference="1130" description="A[8,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.008746808623196758"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="controller.A[8,6]" valueReference="1131" description="A[8,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.001983620748868027"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="controller.A[8,7]" valueReference="1132" description="A[8,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.009072509001661982"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="controller.A[8,8]" valueReference="1133" description="A[8,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.03765509596786726"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="controller.A[8,9]" valueReference="1134" description="A[8,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.9802678770839792"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="controller.A[8,10]" valueReference="1135" description="A[8,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.043968316552660584"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="controller.A[8,11]" valueReference="1136" description="A[8,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.008707555947276806"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="controller.A[8,12]" valueReference="1137" description="A[8,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.004421434111732472"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="controller.A[8,13]" valueReference="1138" description="A[8,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="controller.A[8,14]" valueReference="1139" description="A[8,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="controller.A[8,15]" valueReference="1140" description="A[8,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.00000745626094774389"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="controller.A[8,16]" valueReference="1141" description="A[8,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="controller.A[8,17]" valueReference="1142" description="A[8,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="controller.A[8,18]" valueReference="1143" description="A[8,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="controller.A[9,1]" valueReference="1144" description="A[9,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.004883662813989475"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="controller.A[9,2]" valueReference="1145" description="A[9,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0049255753023919775"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="controller.A[9,3]" valueReference="1146" description="A[9,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.013771567053118172"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="controller.A[9,4]" valueReference="1147" description="A[9,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.012527774975603104"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="controller.A[9,5]" valueReference="1148" description="A[9,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.01636673797641013"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="controller.A[9,6]" valueReference="1149" description="A[9,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.006307998694380323"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="controller.A[9,7]" valueReference="1150" description="A[9,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.014017095057277336"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="controller.A[9,8]" valueReference="1151" description="A[9,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.9764746572510395"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="controller.A[9,9]" valueReference="1152" description="A[9,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.028875405542928445"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="controller.A[9,10]" valueReference="1153" description="A[9,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.058970114469109935"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="controller.A[9,11]" valueReference="1154" description="A[9,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.022103154977982625"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="controller.A[9,12]" valueReference="1155" description="A[9,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.008863846012449203"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="controller.A[9,13]" valueReference="1156" description="A[9,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="controller.A[9,14]" valueReference="1157" description="A[9,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="controller.A[9,15]" valueReference="1158" description="A[9,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.00001035436452505748"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="controller.A[9,16]" valueReference="1159" description="A[9,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="controller.A[9,17]" valueReference="1160" description="A[9,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="controller.A[9,18]" valueReference="1161" description="A[9,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="controller.A[10,1]" valueReference="1162" description="A[10,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.005723093091095084"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="controller.A[10,2]" valueReference="1163" description="A[10,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.005802580939576762"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="controller.A[10,3]" valueReference="1164" description="A[10,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.019797849972324397"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="controller.A[10,4]" valueReference="1165" description="A[10,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0135508787098905"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="controller.A[10,5]" valueReference="1166" description="A[10,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.032426714880131415"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="controller.A[10,6]" valueReference="1167" description="A[10,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0035307812715757907"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="controller.A[10,7]" valueReference="1168" description="A[10,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.1166716724390015"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="controller.A[10,8]" valueReference="1169" description="A[10,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.053162480957886296"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="controller.A[10,9]" valueReference="1170" description="A[10,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.04431903890631706"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="controller.A[10,10]" valueReference="1171" description="A[10,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.7082503145351712"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="controller.A[10,11]" valueReference="1172" description="A[10,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.2038415684203062"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="controller.A[10,12]" valueReference="1173" description="A[10,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.00971848164529656"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="controller.A[10,13]" valueReference="1174" description="A[10,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="controller.A[10,14]" valueReference="1175" description="A[10,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="controller.A[10,15]" valueReference="1176" description="A[10,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.00006702286932753437"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="controller.A[10,16]" valueReference="1177" description="A[10,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="controller.A[10,17]" valueReference="1178" description="A[10,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="controller.A[10,18]" valueReference="1179" description="A[10,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="controller.A[11,1]" valueReference="1180" description="A[11,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.002578540271888335"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="controller.A[11,2]" valueReference="1181" description="A[11,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0026157962479872138"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="controller.A[11,3]" valueReference="1182" description="A[11,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.009045990904962015"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="controller.A[11,4]" valueReference="1183" description="A[11,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.006085724310824835"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="controller.A[11,5]" valueReference="1184" description="A[11,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.011422202615225554"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="controller.A[11,6]" valueReference="1185" description="A[11,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.001351943994755197"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="controller.A[11,7]" valueReference="1186" description="A[11,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.04518961065726333"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="controller.A[11,8]" valueReference="1187" description="A[11,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.011757492878771989"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="controller.A[11,9]" valueReference="1188" description="A[11,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.01460538239873184"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="controller.A[11,10]" valueReference="1189" description="A[11,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.20824448966731132"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="controller.A[11,11]" valueReference="1190" description="A[11,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.8127889741051698"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="controller.A[11,12]" valueReference="1191" description="A[11,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.023150772853267297"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="controller.A[11,13]" valueReference="1192" description="A[11,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="controller.A[11,14]" valueReference="1193" description="A[11,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="controller.A[11,15]" valueReference="1194" description="A[11,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000030641822446229244"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="controller.A[11,16]" valueReference="1195" description="A[11,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="controller.A[11,17]" valueReference="1196" description="A[11,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="controller.A[11,18]" valueReference="1197" description="A[11,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="controller.A[12,1]" valueReference="1198" description="A[12,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0003615417238810208"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="controller.A[12,2]" valueReference="1199" description="A[12,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0003633976011344952"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="controller.A[12,3]" valueReference="1200" description="A[12,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0009210733084105568"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="controller.A[12,4]" valueReference="1201" description="A[12,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0010022871441064"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="controller.A[12,5]" valueReference="1202" description="A[12,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.001929350579984778"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="controller.A[12,6]" valueReference="1203" description="A[12,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0010836762288003205"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="controller.A[12,7]" valueReference="1204" description="A[12,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0006736289589669454"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="controller.A[12,8]" valueReference="1205" description="A[12,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.004887371259614763"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="controller.A[12,9]" valueReference="1206" description="A[12,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.004900988454774903"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="controller.A[12,10]" valueReference="1207" description="A[12,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.017474416374657763"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="controller.A[12,11]" valueReference="1208" description="A[12,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0275788235838154"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="controller.A[12,12]" valueReference="1209" description="A[12,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.00247465697099153"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="controller.A[12,13]" valueReference="1210" description="A[12,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="controller.A[12,14]" valueReference="1211" description="A[12,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="controller.A[12,15]" valueReference="1212" description="A[12,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0000006316767943976984"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="controller.A[12,16]" valueReference="1213" description="A[12,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="controller.A[12,17]" valueReference="1214" description="A[12,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="controller.A[12,18]" valueReference="1215" description="A[12,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="controller.A[13,1]" valueReference="1216" description="A[13,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.554336978773828"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="controller.A[13,2]" valueReference="1217" description="A[13,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-2.385036179459326"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="controller.A[13,3]" valueReference="1218" description="A[13,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.4255650761669685"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="controller.A[13,4]" valueReference="1219" description="A[13,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.9810515687614"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="controller.A[13,5]" valueReference="1220" description="A[13,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.5210597455236791"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="controller.A[13,6]" valueReference="1221" description="A[13,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.6402309225875362"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="controller.A[13,7]" valueReference="1222" description="A[13,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.1761708274518707"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="controller.A[13,8]" valueReference="1223" description="A[13,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.16977199942277754"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="controller.A[13,9]" valueReference="1224" description="A[13,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.2893511559803668"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="controller.A[13,10]" valueReference="1225" description="A[13,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.30885169876495155"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="controller.A[13,11]" valueReference="1226" description="A[13,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.25587594518185136"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="controller.A[13,12]" valueReference="1227" description="A[13,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.17867581596297033"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="controller.A[13,13]" valueReference="1228" description="A[13,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.32290653704528416"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="controller.A[13,14]" valueReference="1229" description="A[13,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.2480103853483579"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="controller.A[13,15]" valueReference="1230" description="A[13,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.00003306614391457832"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="controller.A[13,16]" valueReference="1231" description="A[13,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="controller.A[13,17]" valueReference="1232" description="A[13,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="controller.A[13,18]" valueReference="1233" description="A[13,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="controller.A[14,1]" valueReference="1234" description="A[14,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.31631410562051465"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="controller.A[14,2]" valueReference="1235" description="A[14,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.3609421973837348"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="controller.A[14,3]" valueReference="1236" description="A[14,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.8134516717202844"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="controller.A[14,4]" valueReference="1237" description="A[14,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.5598047062162878"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="controller.A[14,5]" valueReference="1238" description="A[14,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.2973255505180051"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="controller.A[14,6]" valueReference="1239" description="A[14,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.3653266504491473"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="controller.A[14,7]" valueReference="1240" description="A[14,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.10052606962342248"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="controller.A[14,8]" valueReference="1241" description="A[14,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.09687478955033106"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="controller.A[14,9]" valueReference="1242" description="A[14,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.16510868951909946"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="controller.A[14,10]" valueReference="1243" description="A[14,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.17623603080470024"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="controller.A[14,11]" valueReference="1244" description="A[14,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.1460071650485548"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="controller.A[14,12]" valueReference="1245" description="A[14,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.10195545866220138"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="controller.A[14,13]" valueReference="1246" description="A[14,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.635057582801194"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="controller.A[14,14]" valueReference="1247" description="A[14,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.8584810571354871"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="controller.A[14,15]" valueReference="1248" description="A[14,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000018868103949857256"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="controller.A[14,16]" valueReference="1249" description="A[14,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="controller.A[14,17]" valueReference="1250" description="A[14,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="controller.A[14,18]" valueReference="1251" description="A[14,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="controller.A[15,1]" valueReference="1252" description="A[15,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0000000007826112438944316"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="controller.A[15,2]" valueReference="1253" description="A[15,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0000000007878161654417141"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="controller.A[15,3]" valueReference="1254" description="A[15,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000000002074340884398806"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="controller.A[15,4]" valueReference="1255" description="A[15,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0000000020142875519699787"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="controller.A[15,5]" valueReference="1256" description="A[15,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000000002320078044237249"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="controller.A[15,6]" valueReference="1257" description="A[15,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000000002361650308558988"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="controller.A[15,7]" valueReference="1258" description="A[15,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.00000000033445769144475226"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="controller.A[15,8]" valueReference="1259" description="A[15,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0000000006703409794744786"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="controller.A[15,9]" valueReference="1260" description="A[15,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0000000011249955930536786"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="controller.A[15,10]" valueReference="1261" description="A[15,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0000000011095555055625643"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="controller.A[15,11]" valueReference="1262" description="A[15,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.0000000007876574147843925"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="controller.A[15,12]" valueReference="1263" description="A[15,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0000000007084440981707598"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="controller.A[15,13]" valueReference="1264" description="A[15,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="controller.A[15,14]" valueReference="1265" description="A[15,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-252.66187266788756"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="controller.A[15,15]" valueReference="1266" description="A[15,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="controller.A[15,16]" valueReference="1267" description="A[15,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="controller.A[15,17]" valueReference="1268" description="A[15,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="controller.A[15,18]" valueReference="1269" description="A[15,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="controller.A[16,1]" valueReference="1270" description="A[16,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.5543369787730915"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="controller.A[16,2]" valueReference="1271" description="A[16,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-2.3850361794585853"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="controller.A[16,3]" valueReference="1272" description="A[16,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.4255650761689205"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="controller.A[16,4]" valueReference="1273" description="A[16,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.9810515687632958"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="controller.A[16,5]" valueReference="1274" description="A[16,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.5210597455258624"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="controller.A[16,6]" valueReference="1275" description="A[16,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.6402309225897587"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="controller.A[16,7]" valueReference="1276" description="A[16,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.17617082745218546"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="controller.A[16,8]" valueReference="1277" description="A[16,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.16977199942340843"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="controller.A[16,9]" valueReference="1278" description="A[16,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.28935115598142563"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="controller.A[16,10]" valueReference="1279" description="A[16,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.3088516987659959"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="controller.A[16,11]" valueReference="1280" description="A[16,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.25587594518259255"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="controller.A[16,12]" valueReference="1281" description="A[16,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.17867581596363694"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="controller.A[16,13]" valueReference="1282" description="A[16,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.09343081063834502"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="controller.A[16,14]" valueReference="1283" description="A[16,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.07408533195689601"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="controller.A[16,15]" valueReference="1284" description="A[16,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.00003306614391457832"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="controller.A[16,16]" valueReference="1285" description="A[16,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.4163373476836292"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="controller.A[16,17]" valueReference="1286" description="A[16,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.1739250533914619"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="controller.A[16,18]" valueReference="1287" description="A[16,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="controller.A[17,1]" valueReference="1288" description="A[17,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.3163141056229776"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="controller.A[17,2]" valueReference="1289" description="A[17,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.3609421973862137"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="controller.A[17,3]" valueReference="1290" description="A[17,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.8134516717137558"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="controller.A[17,4]" valueReference="1291" description="A[17,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.5598047062099487"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="controller.A[17,5]" valueReference="1292" description="A[17,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.2973255505107033"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="controller.A[17,6]" valueReference="1293" description="A[17,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.3653266504417146"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="controller.A[17,7]" valueReference="1294" description="A[17,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.10052606962236986"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="controller.A[17,8]" valueReference="1295" description="A[17,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.0968747895482214"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="controller.A[17,9]" valueReference="1296" description="A[17,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.1651086895155589"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="controller.A[17,10]" valueReference="1297" description="A[17,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.17623603080120828"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="controller.A[17,11]" valueReference="1298" description="A[17,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.14600716504607586"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="controller.A[17,12]" valueReference="1299" description="A[17,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.10195545865997174"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="controller.A[17,13]" valueReference="1300" description="A[17,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.05331320917848258"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="controller.A[17,14]" valueReference="1301" description="A[17,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.04227435010666928"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="controller.A[17,15]" valueReference="1302" description="A[17,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000018868103949857256"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="controller.A[17,16]" valueReference="1303" description="A[17,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.6883707919796765"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="controller.A[17,17]" valueReference="1304" description="A[17,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.9007554072421564"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="controller.A[17,18]" valueReference="1305" description="A[17,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="controller.A[18,1]" valueReference="1306" description="A[18,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="controller.A[18,2]" valueReference="1307" description="A[18,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="controller.A[18,3]" valueReference="1308" description="A[18,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="controller.A[18,4]" valueReference="1309" description="A[18,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="controller.A[18,5]" valueReference="1310" description="A[18,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="controller.A[18,6]" valueReference="1311" description="A[18,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="controller.A[18,7]" valueReference="1312" description="A[18,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="controller.A[18,8]" valueReference="1313" description="A[18,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="controller.A[18,9]" valueReference="1314" description="A[18,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="controller.A[18,10]" valueReference="1315" description="A[18,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="controller.A[18,11]" valueReference="1316" description="A[18,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="controller.A[18,12]" valueReference="1317" description="A[18,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="controller.A[18,13]" valueReference="1318" description="A[18,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="controller.A[18,14]" valueReference="1319" description="A[18,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="controller.A[18,15]" valueReference="1320" description="A[18,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="controller.A[18,16]" valueReference="1321" description="A[18,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="controller.A[18,17]" valueReference="1322" description="A[18,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-252.66187266788756"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="controller.A[18,18]" valueReference="1323" description="A[18,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="controller.B[1,1]" valueReference="2000" description="B[1,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-44.57620704842205"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="controller.B[2,1]" valueReference="2001" description="B[2,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-1.4804002078778002"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="controller.B[3,1]" valueReference="2002" description="B[3,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-11.26610690622055"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="controller.B[4,1]" valueReference="2003" description="B[4,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="2.608927412405201"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="controller.B[5,1]" valueReference="2004" description="B[5,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-2.3103871734581176"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="controller.B[6,1]" valueReference="2005" description="B[6,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-6.0811805641223176"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="controller.B[7,1]" valueReference="2006" description="B[7,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.21631741273487048"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="controller.B[8,1]" valueReference="2007" description="B[8,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.01939159308686064"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="controller.B[9,1]" valueReference="2008" description="B[9,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.30249110942828134"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="controller.B[10,1]" valueReference="2009" description="B[10,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.3549809376393674"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="controller.B[11,1]" valueReference="2010" description="B[11,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-0.15997636746146857"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="controller.B[12,1]" valueReference="2011" description="B[12,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.022368853897211223"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="controller.B[13,1]" valueReference="2012" description="B[13,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-12.34410028050572"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="controller.B[14,1]" valueReference="2013" description="B[14,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-7.0437535101653985"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="controller.B[15,1]" valueReference="2014" description="B[15,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0.000000048441101056633085"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="controller.B[16,1]" valueReference="2015" description="B[16,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-12.344100280551304"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="controller.B[17,1]" valueReference="2016" description="B[17,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="-7.043753510012942"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="controller.B[18,1]" valueReference="2017" description="B[18,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="controller.C[1,1]" valueReference="3000" description="C[1,1] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="controller.C[1,2]" valueReference="3001" description="C[1,2] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="controller.C[1,3]" valueReference="3002" description="C[1,3] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="controller.C[1,4]" valueReference="3003" description="C[1,4] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="controller.C[1,5]" valueReference="3004" description="C[1,5] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="controller.C[1,6]" valueReference="3005" description="C[1,6] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="controller.C[1,7]" valueReference="3006" description="C[1,7] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="controller.C[1,8]" valueReference="3007" description="C[1,8] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="controller.C[1,9]" valueReference="3008" description="C[1,9] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="controller.C[1,10]" valueReference="3009" description="C[1,10] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="controller.C[1,11]" valueReference="3010" description="C[1,11] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="controller.C[1,12]" valueReference="3011" description="C[1,12] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="controller.C[1,13]" valueReference="3012" description="C[1,13] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="controller.C[1,14]" valueReference="3013" description="C[1,14] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="controller.C[1,15]" valueReference="3014" description="C[1,15] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="controller.C[1,16]" valueReference="3015" description="C[1,16] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="controller.C[1,17]" valueReference="3016" description="C[1,17] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="controller.C[1,18]" valueReference="3017" description="C[1,18] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="controller.x[1]" valueReference="4000" description="Controller state 1 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="controller.x[2]" valueReference="4001" description="Controller state 2 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="controller.x[3]" valueReference="4002" description="Controller state 3 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="controller.x[4]" valueReference="4003" description="Controller state 4 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="controller.x[5]" valueReference="4004" description="Controller state 5 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="controller.x[6]" valueReference="4005" description="Controller state 6 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="controller.x[7]" valueReference="4006" description="Controller state 7 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="controller.x[8]" valueReference="4007" description="Controller state 8 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="controller.x[9]" valueReference="4008" description="Controller state 9 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="controller.x[10]" valueReference="4009" description="Controller state 10 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="controller.x[11]" valueReference="4010" description="Controller state 11 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="controller.x[12]" valueReference="4011" description="Controller state 12 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="controller.x[13]" valueReference="4012" description="Controller state 13 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="controller.x[14]" valueReference="4013" description="Controller state 14 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="controller.x[15]" valueReference="4014" description="Controller state 15 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="controller.x[16]" valueReference="4015" description="Controller state 16 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="controller.x[17]" valueReference="4016" description="Controller state 17 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="controller.x[18]" valueReference="4017" description="Controller state 18 (discrete; changes at the samples)" causality="local" variability="discrete">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
