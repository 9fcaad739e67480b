<?xml version="1.0" encoding="UTF-8"?>
<!--
  grimace-face built-in face: the styles, discrete choices of identity (a grimace-face
  extension). One style of each kind is the default (default="true"); a kind without one
  (beards, glasses) draws nothing unless chosen. Overlays are drawn in white and greys and
  multiplied with their themable colour (tint), so one drawing takes every hair colour.
-->
<facedata>
	<!-- hair: short, the built-in face's own hair (hair.svg) -->
	<style kind="hair" id="short" label="short, tousled" default="true">
		<overlay id="hair" url="hair" x="-190" y="-268" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
</facedata>
