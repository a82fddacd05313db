<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="commuter_combustion" vClass="passenger" emissionClass="HBEFA3/PC_G_EU4"/>
    <vType id="commuter_electric" vClass="passenger" emissionClass="Energy/unknown">
        <param key="has.battery.device" value="true"/>
        <param key="maximumBatteryCapacity" value="60000"/>
        <param key="actualBatteryCapacity" value="30000"/>
        <param key="maximumPower" value="150000"/>
        <param key="vehicleMass" value="1800"/>
        <param key="frontSurfaceArea" value="2.2"/>
        <param key="airDragCoefficient" value="0.29"/>
        <param key="constantPowerIntake" value="300"/>
        <param key="propulsionEfficiency" value="0.9"/>
        <param key="recuperationEfficiency" value="0.7"/>
    </vType>
    <vType id="bus" vClass="bus" emissionClass="HBEFA3/Bus" length="12" personCapacity="70"/>
</additional>
