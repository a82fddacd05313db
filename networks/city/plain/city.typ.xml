<?xml version="1.0" encoding="UTF-8"?>
<types>
    <type id="arterial" numLanes="2" speed="22.22" priority="9"/>
    <type id="ring" numLanes="2" speed="16.67" priority="8"/>
    <type id="cbd" numLanes="2" speed="13.89" priority="6"/>
    <type id="residential" numLanes="1" speed="13.89" priority="3"/>
    <type id="lot" numLanes="1" speed="8.33" priority="2"/>
</types>
