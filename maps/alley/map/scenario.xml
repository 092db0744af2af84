<?xml version="1.0" encoding="UTF-8"?>

<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="542"/>
  <scenario:fire scenario:location="524"/>
  <scenario:fire scenario:location="525"/>
  <scenario:firestation scenario:location="543"/>
  <scenario:firebrigade scenario:location="470"/>
  <scenario:firebrigade scenario:location="470"/>
  <scenario:firebrigade scenario:location="470"/>
  <scenario:firebrigade scenario:location="471"/>
  <scenario:firebrigade scenario:location="471"/>
  <scenario:firebrigade scenario:location="471"/>
  <scenario:firebrigade scenario:location="472"/>
  <scenario:firebrigade scenario:location="472"/>
  <scenario:firebrigade scenario:location="472"/>
  <scenario:firebrigade scenario:location="473"/>
  <scenario:firebrigade scenario:location="473"/>
  <scenario:firebrigade scenario:location="473"/>
  <scenario:firebrigade scenario:location="495"/>
  <scenario:firebrigade scenario:location="495"/>
  <scenario:firebrigade scenario:location="495"/>
  <scenario:firebrigade scenario:location="496"/>
  <scenario:firebrigade scenario:location="496"/>
  <scenario:firebrigade scenario:location="496"/>
  <scenario:firebrigade scenario:location="497"/>
  <scenario:firebrigade scenario:location="497"/>
  <scenario:firebrigade scenario:location="497"/>
  <scenario:firebrigade scenario:location="498"/>
  <scenario:firebrigade scenario:location="498"/>
  <scenario:firebrigade scenario:location="498"/>
</scenario:scenario>
