<!-- A work cell for a UR5 standing at the origin of its base frame (issue 13): a table under
     it, a wall beside it and a shelf board in front, so that many straight joint-space motions
     are blocked. Metres, the robot's root-link frame. Our own data (no third-party content). -->
<scene>
  <box name="table" size="1.6 1.6 0.05"><origin xyz="0 0 -0.03"/></box>
  <box name="wall" size="1.6 0.05 1.4"><origin xyz="0 0.55 0.7"/></box>
  <box name="shelf" size="0.35 0.5 0.02"><origin xyz="0.55 -0.15 0.35"/></box>
</scene>
