<scene version="2.1.0">
<!-- Test scene for scripts/make_scenario.py on non-flat ground: a 300 m ground plane tilted by 5.71 deg about y
     (ground z = 0.1 x) and one 20 x 30 m building. Used by test/field/test_generator_smoke.cpp. -->
  <bsdf type="itu-radio-material" id="concrete">
    <string name="type" value="concrete"/>
    <float name="thickness" value="0.2"/>
  </bsdf>
  <shape type="rectangle" id="ground">
    <transform name="to_world">
      <scale x="150" y="150"/>
      <rotate y="1" angle="-5.71"/>
    </transform>
    <ref id="concrete" name="bsdf"/>
  </shape>
  <shape type="cube" id="building_a">
    <transform name="to_world">
      <scale x="10" y="15" z="20"/>
      <translate x="20" y="0" z="2"/>
    </transform>
    <ref id="concrete" name="bsdf"/>
  </shape>
</scene>
