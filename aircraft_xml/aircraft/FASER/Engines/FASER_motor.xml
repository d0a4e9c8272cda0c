<?xml version='1.0' encoding='UTF-8'?>
<electric_engine name="FASER_motor">
  <!-- rated power = the upper power limit: r765 AC.Prop.ThrottleOutputLimit.Upper. The throttle position is the shaft power fraction P/P_rated that Systems/motor.xml computes. -->
  <power unit="WATTS">1900</power>
</electric_engine>
