<?xml version="1.0" encoding="UTF-8"?>
<facedata>
  <!-- hair: long, rosa's own (hair.svg), tinted with the themable hair colour -->
  <style kind="hair" id="long" label="long" default="true">
    <overlay id="hair" url="hair.svg" x="-230" y="-286" scale="1" alpha="1" width="460" height="548" tint="hair:0x8A4A2B"/>
  </style>
</facedata>
