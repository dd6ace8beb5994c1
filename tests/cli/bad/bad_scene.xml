<?xml version="1.0" ?>
<commonRoad timeStepSize="0.1">
  <lanelet id="1">
    <leftBound>
