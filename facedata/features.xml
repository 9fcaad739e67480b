<?xml version="1.0" encoding="UTF-8"?>
<!--
  grimace-face built-in face, file 2 of 6: the features (needs muscles.xml).

  Every feature is mirrored: its segments are drawn as written (the viewer's left half, x < 0)
  and again at x -> -x. Fills are not mirrored (as in 2009 files): they are drawn as written,
  clipped to the outline and its mirror image, so they draw both sides (both irises). Features that cross the midline (head, nose tip, lips, mouth, chin) are halves
  that end on x = 0 with a horizontal tangent, so the two halves join without a seam.

  Draw order (zindex): ears 0, head 1, wrinkles 2, nose 3, mouth 4, lower lip 5, eyes 6,
  brows 7; the hair (a style: styles.xml) goes over everything.

  Colours: "line:", "skin:", "iris:", "lips:" and "hair:" are themable colours (a
  grimace-face extension: NAME:0xRRGGBB, overridden by the CSS custom property
  - -grimace-NAME on the element; the number is the fallback).
-->
<facedata>
	<!-- ============================================================== ears -->
	<feature stroked="true" filled="true" mirrored="true" static="true" zindex="0">
		<fill id="ear_skin">
			<draw>
				<beginFill color="skin:0xF4C9A6" alpha="1"/>
				<drawRect x="-210" y="-60" width="70" height="130"/>
				<drawRect x="140" y="-60" width="70" height="130"/>
				<endFill/>
			</draw>
		</fill>
		<segment id="ear_rim" label="ear" color="line:0x3B2A20" width="3" alpha="1">
			<spline type="cubicbezier">
				<point id="ear_top" x="-160" y="-32"/>
				<point x="-194" y="-50"/>
				<point x="-200" y="44"/>
				<point id="ear_lobe" x="-156" y="52"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="3" maxwidth="3.5" endwidth="3" color="line:0x3B2A20" alpha="1"/>
			</strokestyle>
		</segment>
		<!-- closes the outline under the head; the head covers it -->
		<segment id="ear_base" label="ear base (hidden)" color="line:0x3B2A20" width="1" alpha="1">
			<spline type="line">
				<point ref="ear_lobe"/>
				<point ref="ear_top"/>
			</spline>
		</segment>
	</feature>
	<feature stroked="true" filled="false" mirrored="true" static="true" zindex="0">
		<segment id="ear_fold" label="inner ear" color="line:0x3B2A20" width="2" alpha="0.8">
			<spline type="cubicbezier">
				<point x="-165" y="-16"/>
				<point x="-182" y="-26"/>
				<point x="-186" y="24"/>
				<point x="-167" y="30"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.5" maxwidth="2.4" endwidth="0.8" color="line:0x3B2A20" alpha="0.7"/>
			</strokestyle>
		</segment>
	</feature>

	<!-- ============================================================== head -->
	<feature stroked="true" filled="true" mirrored="true" static="true" zindex="1">
		<fill>
			<draw>
				<beginFill color="skin:0xF4C9A6" alpha="1"/>
				<drawRect x="-200" y="-260" width="400" height="520"/>
				<endFill/>
			</draw>
		</fill>
		<segment id="head_crown" label="head, crown to temple" color="line:0x3B2A20" width="4" alpha="1">
			<spline type="cubicbezier">
				<point x="0" y="-232"/>
				<point x="-96" y="-232"/>
				<point x="-165" y="-150"/>
				<point id="head_temple" x="-165" y="-30"/>
			</spline>
		</segment>
		<segment id="head_cheek" label="head, cheek" color="line:0x3B2A20" width="4" alpha="1">
			<spline type="cubicbezier">
				<point ref="head_temple"/>
				<point x="-165" y="40"/>
				<point x="-154" y="104"/>
				<point id="head_jawline" x="-128" y="152"/>
			</spline>
		</segment>
		<segment id="head_jaw" label="head, jaw to chin" color="line:0x3B2A20" width="4" alpha="1">
			<spline type="cubicbezier">
				<point ref="head_jawline"/>
				<point x="-100" y="198"/>
				<point x="-52" y="232"/>
				<point x="0" y="232"/>
			</spline>
		</segment>
	</feature>

	<!-- ============================================================== wrinkles
	     Invisible in the neutral face: each one's opacity is an alpha mapping of a muscle in
	     the "wrinkle" group, which the emotions contract. -->

	<!-- horizontal forehead lines (surprise, fear, sadness) -->
	<feature stroked="true" filled="false" mirrored="true" zindex="2">
		<segment id="wr_forehead_1" label="forehead line, low" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="-7" y="-101"/>
				<point x="-26" y="-105"/>
				<point x="-50" y="-105"/>
				<point x="-70" y="-98"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.4" maxwidth="2.4" endwidth="0.3" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="forehead_lines">
				<mapping type="sine"><values x0="0.05" x1="0.7" y0="0" y1="0.8"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="forehead_lines" weight="1"/>
			<addmuscle group="brow" muscle="frontalis_medial" nodenum="0" weight="0.35"/>
			<addmuscle group="brow" muscle="frontalis_medial" nodenum="1" weight="0.3"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="2" weight="0.3"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="3" weight="0.3"/>
		</segment>
		<segment id="wr_forehead_2" label="forehead line, middle" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="-10" y="-118"/>
				<point x="-28" y="-122"/>
				<point x="-48" y="-122"/>
				<point x="-64" y="-116"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.4" maxwidth="2.2" endwidth="0.3" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="forehead_lines">
				<mapping type="sine"><values x0="0.15" x1="0.8" y0="0" y1="0.75"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="forehead_lines" weight="1"/>
			<addmuscle group="brow" muscle="frontalis_medial" nodenum="0" weight="0.2"/>
			<addmuscle group="brow" muscle="frontalis_medial" nodenum="1" weight="0.15"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="2" weight="0.15"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="3" weight="0.15"/>
		</segment>
		<segment id="wr_forehead_3" label="forehead line, high" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="-14" y="-134"/>
				<point x="-28" y="-137"/>
				<point x="-44" y="-137"/>
				<point x="-56" y="-133"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.3" maxwidth="1.8" endwidth="0.3" color="line:0x3B2A20" alpha="0.7"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="forehead_lines">
				<mapping type="sine"><values x0="0.35" x1="0.95" y0="0" y1="0.65"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="forehead_lines" weight="0.6"/>
		</segment>
	</feature>

	<!-- vertical lines between the brows (anger, disgust, concentration) -->
	<feature stroked="true" filled="false" mirrored="true" zindex="2">
		<segment id="wr_glabella" label="line between the brows" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="-10" y="-60"/>
				<point x="-11" y="-52"/>
				<point x="-11" y="-42"/>
				<point x="-8" y="-32"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.3" maxwidth="2.4" endwidth="0.5" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="glabella_lines">
				<mapping type="sine"><values x0="0.05" x1="0.7" y0="0" y1="0.85"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="glabella_lines" weight="1"/>
			<addmuscle group="brow" muscle="corrugator" weight="0.3"/>
		</segment>
	</feature>

	<!-- nasolabial folds, nose wing to beside the mouth corner (joy, disgust) -->
	<feature stroked="true" filled="false" mirrored="true" zindex="2">
		<segment id="wr_nasolabial" label="nasolabial fold" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="-38" y="72"/>
				<point x="-50" y="90"/>
				<point x="-57" y="108"/>
				<point x="-59" y="130"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="1.2" maxwidth="3.2" endwidth="0.3" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="nasolabial_folds" keepsmall="true">
				<mapping type="sine"><values x0="0.05" x1="0.7" y0="0" y1="0.9"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="nasolabial_folds" weight="1"/>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.2"/>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.5"/>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.85"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.6"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.5"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.3"/>
			<addmuscle group="mouth" muscle="risorius" nodenum="2" weight="0.3"/>
			<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="0.7"/>
			<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="0.15"/>
			<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="0.6"/>
		</segment>
		<!-- the crease beside a tucked-in mouth corner (AU14, contempt): it stays beside the
		     corner, whatever moves the corner -->
		<segment id="wr_corner_dimple" label="crease beside the mouth corner" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="quadraticbezier">
				<point x="-54" y="139"/>
				<point x="-59.5" y="146"/>
				<point x="-55" y="153"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.3" maxwidth="2.2" endwidth="0.3" color="line:0x3B2A20" alpha="0.85"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="corner_dimples">
				<mapping type="sine"><values x0="0.05" x1="0.7" y0="0" y1="0.85"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="corner_dimples" weight="1"/>
			<addmuscle group="mouth" muscle="buccinator" weight="0.75"/>
			<addmuscle group="mouth" muscle="zygomaticus_major" weight="0.95"/>
			<addmuscle group="mouth" muscle="risorius" weight="1"/>
			<addmuscle group="mouth" muscle="depressor_anguli_oris" weight="0.9"/>
			<addmuscle group="mouth" muscle="orbicularis_oris" weight="0.8"/>
			<addmuscle group="mouth" muscle="levator_labii" weight="0.12"/>
			<addmuscle group="mouth" muscle="jaw" weight="0.25"/>
		</segment>
	</feature>

	<!-- crow's feet and the cheek line under the lower lid (joy) -->
	<feature stroked="true" filled="false" mirrored="true" zindex="2">
		<segment id="wr_crowsfeet_1" label="crow's foot, upper" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="quadraticbezier">
				<point x="-107" y="-6"/>
				<point x="-113" y="-9"/>
				<point x="-120" y="-15"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="1.8" maxwidth="2" endwidth="0.3" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="crows_feet">
				<mapping type="sine"><values x0="0.05" x1="0.7" y0="0" y1="0.8"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="crows_feet" weight="1"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" weight="0.2"/>
		</segment>
		<segment id="wr_crowsfeet_2" label="crow's foot, middle" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="quadraticbezier">
				<point x="-108" y="3"/>
				<point x="-115" y="3"/>
				<point x="-123" y="4"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="1.8" maxwidth="2" endwidth="0.3" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="crows_feet">
				<mapping type="sine"><values x0="0.1" x1="0.75" y0="0" y1="0.8"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="crows_feet" weight="1"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" weight="0.25"/>
		</segment>
		<segment id="wr_crowsfeet_3" label="crow's foot, lower" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="quadraticbezier">
				<point x="-106" y="11"/>
				<point x="-112" y="15"/>
				<point x="-118" y="21"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="1.8" maxwidth="2" endwidth="0.3" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="crows_feet">
				<mapping type="sine"><values x0="0.15" x1="0.8" y0="0" y1="0.8"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="crows_feet" weight="1"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" weight="0.3"/>
		</segment>
		<segment id="wr_lowerlid" label="cheek line under the lower lid" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="-44" y="28"/>
				<point x="-55" y="35"/>
				<point x="-75" y="35"/>
				<point x="-88" y="25"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.3" maxwidth="1.8" endwidth="0.3" color="line:0x3B2A20" alpha="0.7"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="lowerlid_lines">
				<mapping type="sine"><values x0="0.05" x1="0.7" y0="0" y1="0.7"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="lowerlid_lines" weight="1"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" nodenum="0" weight="0.4"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" nodenum="1" weight="0.6"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" nodenum="2" weight="0.6"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" nodenum="3" weight="0.4"/>
		</segment>
	</feature>

	<!-- nose-bridge wrinkles (disgust) -->
	<feature stroked="true" filled="false" mirrored="true" zindex="2">
		<segment id="wr_nose_1" label="nose wrinkle, upper" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="quadraticbezier">
				<point x="-4" y="24"/>
				<point x="-11" y="21"/>
				<point x="-18" y="26"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.4" maxwidth="2.8" endwidth="0.6" color="line:0x3B2A20" alpha="0.9"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="nose_wrinkles" keepsmall="true">
				<mapping type="sine"><values x0="0.05" x1="0.6" y0="0" y1="0.8"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="nose_wrinkles" weight="1"/>
		</segment>
		<segment id="wr_nose_2" label="nose wrinkle, lower" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="quadraticbezier">
				<point x="-5" y="34"/>
				<point x="-12" y="31"/>
				<point x="-19" y="37"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.4" maxwidth="2.8" endwidth="0.6" color="line:0x3B2A20" alpha="0.9"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="nose_wrinkles" keepsmall="true">
				<mapping type="sine"><values x0="0.2" x1="0.8" y0="0" y1="0.75"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="nose_wrinkles" weight="1.3"/>
		</segment>
	</feature>

	<!-- chin dimpling (sadness, pouting) -->
	<feature stroked="true" filled="false" mirrored="true" zindex="2">
		<segment id="wr_chin" label="chin crease" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="0" y="203"/>
				<point x="-9" y="203"/>
				<point x="-18" y="201"/>
				<point x="-24" y="194"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="1.8" maxwidth="2" endwidth="0.3" color="line:0x3B2A20" alpha="0.8"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="chin_dimples">
				<mapping type="sine"><values x0="0.05" x1="0.7" y0="0" y1="0.75"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="chin_dimples" weight="1"/>
			<addmuscle group="mouth" muscle="mentalis" weight="0.7"/>
			<addmuscle group="mouth" muscle="jaw" weight="0.45"/>
		</segment>
		<segment id="wr_dimple" label="chin dimple" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="quadraticbezier">
				<point x="-7" y="212"/>
				<point x="-12" y="216"/>
				<point x="-17" y="211"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0.3" maxwidth="1.6" endwidth="0.3" color="line:0x3B2A20" alpha="0.7"/>
			</strokestyle>
			<alphamapping group="wrinkle" sourcemuscle="chin_dimples">
				<mapping type="sine"><values x0="0.3" x1="0.9" y0="0" y1="0.6"/></mapping>
			</alphamapping>
			<addmuscle group="wrinkle" muscle="chin_dimples" weight="0.6"/>
			<addmuscle group="mouth" muscle="mentalis" weight="0.5"/>
			<addmuscle group="mouth" muscle="jaw" weight="0.3"/>
		</segment>
	</feature>

	<!-- ============================================================== nose -->
	<feature stroked="true" filled="false" mirrored="true" zindex="3">
		<segment id="nose_tip" label="nose, underside" color="line:0x3B2A20" width="3" alpha="1">
			<spline type="cubicbezier">
				<point x="0" y="95"/>
				<point x="-7" y="95"/>
				<point x="-14" y="94"/>
				<point id="nose_wingbase" x="-19" y="90"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="3.4" maxwidth="3.8" endwidth="3" color="line:0x3B2A20" alpha="1"/>
			</strokestyle>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.15"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.15"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.3"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.35"/>
		</segment>
		<segment id="nose_wing" label="nose, nostril wing" color="line:0x3B2A20" width="3" alpha="1">
			<spline type="cubicbezier">
				<point ref="nose_wingbase"/>
				<point x="-30" y="86"/>
				<point x="-32" y="71"/>
				<point x="-21" y="67"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="3" maxwidth="4" endwidth="0.5" color="line:0x3B2A20" alpha="1"/>
			</strokestyle>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.45"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.45"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.35"/>
		</segment>
		<segment id="nose_side" label="nose, side of the bridge" color="line:0x3B2A20" width="1.5" alpha="1">
			<spline type="quadraticbezier">
				<point x="-13" y="40"/>
				<point x="-15" y="54"/>
				<point x="-20" y="62"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="0" maxwidth="1.6" endwidth="0.4" color="line:0x3B2A20" alpha="0.45"/>
			</strokestyle>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.3"/>
		</segment>
	</feature>

	<!-- ============================================================== mouth
	     The outline is the inner edge of the upper lip and of the lower lip: closed lips make
	     it a line, parted lips show the fills inside it (dark mouth, tongue, teeth). -->
	<feature stroked="true" filled="true" mirrored="true" zindex="4">
		<fill id="mouth_inside">
			<draw>
				<beginFill color="0x4A1C1E" alpha="1"/>
				<drawRect x="-80" y="90" width="160" height="140"/>
				<endFill/>
			</draw>
		</fill>
		<fill id="tongue">
			<draw>
				<beginFill color="0xC45A5E" alpha="1"/>
				<drawEllipse x="-34" y="151" width="68" height="44"/>
				<endFill/>
			</draw>
			<addmuscle group="mouth" muscle="jaw" weight="0.75"/>
			<addmuscle group="mouth" muscle="jaw_speech" weight="0.75"/>
		</fill>
		<fill id="teeth_lower">
			<draw>
				<lineStyle thickness="1.2" color="0x9A8A80" alpha="1"/>
				<beginFill color="0xEEE8DC" alpha="1"/>
				<moveTo x="-72" y="147"/>
				<curveTo controlX="0" controlY="161" anchorX="72" anchorY="147"/>
				<lineTo x="72" y="215"/>
				<lineTo x="-72" y="215"/>
				<lineTo x="-72" y="147"/>
				<endFill/>
			</draw>
			<addmuscle group="mouth" muscle="jaw" weight="1"/>
			<addmuscle group="mouth" muscle="jaw_speech" weight="1"/>
		</fill>
		<fill id="teeth_upper">
			<draw>
				<lineStyle thickness="1.2" color="0x9A8A80" alpha="1"/>
				<beginFill color="0xFFFFFF" alpha="1"/>
				<moveTo x="-72" y="100"/>
				<lineTo x="72" y="100"/>
				<lineTo x="72" y="146"/>
				<curveTo controlX="0" controlY="158" anchorX="-72" anchorY="146"/>
				<lineTo x="-72" y="100"/>
				<endFill/>
			</draw>
		</fill>
		<segment id="lip_upper" label="upper lip, inner edge" color="line:0x3B2A20" width="3" alpha="1">
			<spline type="cubicbezier">
				<point id="mouth_top" x="0" y="148"/>
				<point x="-16" y="148"/>
				<point x="-40" y="148"/>
				<point id="mouth_corner" x="-50" y="146"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="4.6" maxwidth="5.2" endwidth="2" color="line:0x3B2A20" alpha="1"/>
			</strokestyle>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.4"/>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="risorius" nodenum="2" weight="1"/>
			<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="2" weight="0.3"/>
			<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.8"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.8"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.85"/>
			<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.12"/>
			<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="2" weight="0.5"/>
			<addmuscle group="mouth" muscle="platysma" nodenum="1" weight="2.5"/>
			<addmuscle group="mouth" muscle="platysma" nodenum="2" weight="1"/>
			<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="mentalis" nodenum="0" weight="1"/>
			<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="1"/>
			<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="0.5"/>
			<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="0.25"/>
			<addmuscle group="mouth" muscle="buccinator" nodenum="2" weight="0.5"/>
			<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="jaw_speech" nodenum="2" weight="0.15"/>
			<addmuscle group="mouth" muscle="jaw_speech" nodenum="3" weight="0.45"/>
			<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.25"/>
			<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.9"/>
			<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="1"/>
		</segment>
		<segment id="lip_lower" label="lower lip, inner edge" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point ref="mouth_corner"/>
				<point x="-40" y="148"/>
				<point x="-16" y="148"/>
				<point id="mouth_bottom" x="0" y="148"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="1.4" maxwidth="2.8" endwidth="2.8" color="line:0x3B2A20" alpha="0.9"/>
			</strokestyle>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.3"/>
			<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="1"/>
			<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
			<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.5"/>
			<addmuscle group="mouth" muscle="platysma" nodenum="1" weight="1"/>
			<addmuscle group="mouth" muscle="platysma" nodenum="2" weight="2.5"/>
			<addmuscle group="mouth" muscle="depressor_labii" nodenum="1" weight="0.9"/>
			<addmuscle group="mouth" muscle="depressor_labii" nodenum="2" weight="1"/>
			<addmuscle group="mouth" muscle="depressor_labii" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.5"/>
			<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="1"/>
			<addmuscle group="mouth" muscle="mentalis" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="jaw" nodenum="1" weight="0.85"/>
			<addmuscle group="mouth" muscle="jaw" nodenum="2" weight="1"/>
			<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.5"/>
			<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.9"/>
			<addmuscle group="mouth" muscle="jaw_speech" nodenum="2" weight="1"/>
			<addmuscle group="mouth" muscle="jaw_speech" nodenum="3" weight="1"/>
			<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.9"/>
			<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.25"/>
		</segment>
	</feature>

	<!-- the lower edge of the lower lip -->
	<feature stroked="true" filled="false" mirrored="true" zindex="5">
		<segment id="lip_lower_edge" label="lower lip, outer edge" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point x="0" y="171"/>
				<point x="-8" y="171"/>
				<point x="-17" y="169.5"/>
				<point x="-25" y="165"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="2.4" maxwidth="2.6" endwidth="0.3" color="line:0x3B2A20" alpha="0.75"/>
			</strokestyle>
			<addmuscle group="mouth" muscle="jaw" weight="1"/>
			<addmuscle group="mouth" muscle="depressor_labii" weight="0.85"/>
			<addmuscle group="mouth" muscle="mentalis" weight="1.1"/>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.15"/>
			<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.3"/>
			<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="0.3"/>
			<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="0.3"/>
			<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="0.3"/>
			<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="0" weight="1"/>
			<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="1" weight="1"/>
			<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="2" weight="0.95"/>
			<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="3" weight="0.8"/>
			<addmuscle group="mouth" muscle="jaw_speech" weight="1"/>
			<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.15"/>
			<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="0.25"/>
		</segment>
	</feature>

	<!-- ============================================================== eyes
	     The outline is the upper lid and the lower lid, sharing the eye corners; the fills
	     (eyeball, iris, pupil, highlight) are clipped to it, so a closing lid covers the iris.
	     Gaze (AU61-AU64) moves the fill by the four eye muscles at once (their displacements
	     add up, a grimace-face extension); the eyeball's rectangle moves with it, and is wide
	     enough to fill both eyes at the widest turn (11 units each way). -->
	<feature stroked="true" filled="true" mirrored="true" zindex="6">
		<fill id="iris">
			<draw>
				<beginFill color="0xFCFAF6" alpha="1"/>
				<drawRect x="-112" y="-50" width="224" height="90"/>
				<endFill/>
				<lineStyle thickness="1.5" color="0x1F2A3A" alpha="0.6"/>
				<beginFill color="iris:0x4A7BB7" alpha="1"/>
				<drawCircle x="-64" y="3" radius="17"/>
				<drawCircle x="64" y="3" radius="17"/>
				<endFill/>
				<lineStyle thickness="0" color="0x000000" alpha="0"/>
				<beginFill color="0x1A1410" alpha="1"/>
				<drawCircle x="-64" y="3" radius="7"/>
				<drawCircle x="64" y="3" radius="7"/>
				<endFill/>
				<beginFill color="0xFFFFFF" alpha="0.95"/>
				<drawCircle x="-58" y="-3" radius="3.2"/>
				<drawCircle x="70" y="-3" radius="3.2"/>
				<endFill/>
			</draw>
			<addmuscle group="eye" muscle="rectus_medialis" weight="1"/>
			<addmuscle group="eye" muscle="rectus_lateralis" weight="1"/>
			<addmuscle group="eye" muscle="rectus_superior" weight="1"/>
			<addmuscle group="eye" muscle="rectus_inferior" weight="1"/>
		</fill>
		<segment id="lid_upper" label="upper lid" color="line:0x3B2A20" width="4" alpha="1">
			<spline type="cubicbezier">
				<point id="eye_outer" x="-98" y="2"/>
				<point x="-88" y="-22"/>
				<point x="-46" y="-24"/>
				<point id="eye_inner" x="-30" y="5"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="3" maxwidth="6" endwidth="1.6" color="line:0x3B2A20" alpha="1"/>
			</strokestyle>
			<addmuscle group="eye" muscle="levator_palpebrae" nodenum="1" weight="1"/>
			<addmuscle group="eye" muscle="levator_palpebrae" nodenum="2" weight="1"/>
			<addmuscle group="brow" muscle="corrugator" nodenum="2" weight="0.4"/>
			<addmuscle group="eye" muscle="orbicularis_oculi_palpebralis" nodenum="1" weight="0.8333"/>
			<addmuscle group="eye" muscle="orbicularis_oculi_palpebralis" nodenum="2" weight="0.9857"/>
		</segment>
		<segment id="lid_lower" label="lower lid" color="line:0x3B2A20" width="2" alpha="1">
			<spline type="cubicbezier">
				<point ref="eye_inner"/>
				<point x="-44" y="20"/>
				<point x="-84" y="20"/>
				<point ref="eye_outer"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="1.2" maxwidth="2.6" endwidth="1.6" color="line:0x3B2A20" alpha="0.85"/>
			</strokestyle>
			<addmuscle group="eye" muscle="orbicularis_oculi" nodenum="1" weight="1"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" nodenum="2" weight="1"/>
			<addmuscle group="eye" muscle="orbicularis_oculi" nodenum="3" weight="0.15"/>
			<addmuscle group="eye" muscle="orbicularis_oculi_palpebralis" nodenum="1" weight="-0.06"/>
			<addmuscle group="eye" muscle="orbicularis_oculi_palpebralis" nodenum="2" weight="-0.06"/>
		</segment>
	</feature>

	<!-- ============================================================== brows -->
	<feature stroked="true" filled="false" mirrored="true" zindex="7">
		<segment id="brow_line" label="eyebrow" color="line:0x3B2A20" width="7" alpha="1">
			<spline type="cubicbezier">
				<point x="-30" y="-47"/>
				<point x="-52" y="-60"/>
				<point x="-84" y="-62"/>
				<point x="-106" y="-48"/>
			</spline>
			<strokestyle type="brush">
				<values startwidth="8" maxwidth="11" endwidth="2" color="line:0x3B2A20" alpha="1"/>
			</strokestyle>
			<addmuscle group="brow" muscle="frontalis_medial" nodenum="0" weight="1"/>
			<addmuscle group="brow" muscle="frontalis_medial" nodenum="1" weight="0.6"/>
			<addmuscle group="brow" muscle="frontalis_medial" nodenum="2" weight="0.15"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="0" weight="0.15"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="1" weight="0.5"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="2" weight="0.9"/>
			<addmuscle group="brow" muscle="frontalis_lateral" nodenum="3" weight="0.8"/>
			<addmuscle group="brow" muscle="corrugator" nodenum="0" weight="1"/>
			<addmuscle group="brow" muscle="corrugator" nodenum="1" weight="0.65"/>
			<addmuscle group="brow" muscle="corrugator" nodenum="2" weight="0.35"/>
			<addmuscle group="brow" muscle="corrugator" nodenum="3" weight="0.1"/>
			<addmuscle group="brow" muscle="procerus" nodenum="0" weight="1"/>
			<addmuscle group="brow" muscle="procerus" nodenum="1" weight="0.85"/>
			<addmuscle group="brow" muscle="procerus" nodenum="2" weight="0.6"/>
			<addmuscle group="brow" muscle="procerus" nodenum="3" weight="0.4"/>
		</segment>
	</feature>
</facedata>
