<?xml version="1.0" encoding="UTF-8"?>
<!--
  grimace-face built-in face, the styles: the discrete choices of an identity (a grimace-face
  extension). A <style> is a group of features and overlays drawn only when it is chosen
  (applyIdentity); one style per kind is the default, and a kind without one (beards, glasses)
  draws nothing unless chosen. Ids are global, so each style's ids start with its name.

  Kinds: hair (the default: short), beard, glasses. Colours: the hair and the beards take the
  "hair:" slot, the glasses "frame:", ink "line:" (see features.xml).
  Art: facedata/hair.svg (the short hair) and facedata/styles/hair-NAME.svg, drawn for this
  project in white and greys for the hair tint, their viewBoxes in face units.
  docs/face-authoring.md, "Adding a hair style (or beard, glasses)", says how to add one.
-->
<facedata>
	<!-- ============================================================== hair
	     Hair styles are tinted overlays drawn over everything, so each keeps its hairline above
	     the brows and forehead lines (face y = -145 near the middle). What hangs behind the head
	     (long hair's back, a bun, a ponytail) is a static feature at zindex -1, under the ears
	     and the head, filled with the hair colour; the head hides what of it lies inside the
	     head's outline. -->
	<!-- Drawn in white and greys in hair.svg; the renderer multiplies it with the themable
	     hair colour (tint, a grimace-face extension). -->
	<style kind="hair" id="short" label="short, tousled" default="true">
		<overlay id="hair" url="hair" x="-190" y="-268" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<style kind="hair" id="long" label="long, parted in the middle">
		<!-- behind the head: the hair that falls behind the neck, seen below the jaw -->
		<feature stroked="true" filled="true" mirrored="true" static="true" zindex="-1">
			<fill>
				<draw>
					<beginFill color="hair:0x5A3825" alpha="1"/>
					<drawRect x="-260" y="-260" width="520" height="640"/>
					<endFill/>
					<beginFill color="line:0x3B2A20" alpha="0.2"/>
					<drawEllipse x="-150" y="170" width="300" height="150"/>
					<endFill/>
				</draw>
			</fill>
			<segment id="hair_long_back_top" label="long hair, behind the crown" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="0" y="-200"/>
					<point x="-120" y="-200"/>
					<point x="-204" y="-120"/>
					<point x="-204" y="0"/>
				</spline>
			</segment>
			<segment id="hair_long_back_side" label="long hair, behind the ears" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="-204" y="0"/>
					<point x="-204" y="120"/>
					<point x="-200" y="220"/>
					<point x="-196" y="268"/>
				</spline>
			</segment>
			<segment id="hair_long_back_ends" label="long hair, the ends behind the neck" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="-196" y="268"/>
					<point x="-150" y="282"/>
					<point x="-60" y="288"/>
					<point x="0" y="288"/>
				</spline>
			</segment>
		</feature>
		<overlay id="hair_long" url="styles/hair-long" x="-232" y="-282" width="464" height="566" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<style kind="hair" id="curly" label="curly, to the chin">
		<overlay id="hair_curly" url="styles/hair-curly" x="-232" y="-296" width="464" height="466" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<!-- nothing: the head's own outline is the scalp -->
	<style kind="hair" id="bald" label="bald"/>
	<style kind="hair" id="bun" label="pulled back into a bun">
		<!-- behind the head: the bun on top, its lower half hidden by the overlay -->
		<feature stroked="true" filled="true" mirrored="true" static="true" zindex="-1">
			<fill>
				<draw>
					<beginFill color="hair:0x5A3825" alpha="1"/>
					<drawRect x="-80" y="-350" width="160" height="160"/>
					<endFill/>
				</draw>
			</fill>
			<segment id="hair_bun_top" label="bun, upper half" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="0" y="-306"/>
					<point x="-30" y="-306"/>
					<point x="-48" y="-286"/>
					<point x="-48" y="-262"/>
				</spline>
			</segment>
			<segment id="hair_bun_bottom" label="bun, lower half" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="-48" y="-262"/>
					<point x="-48" y="-238"/>
					<point x="-30" y="-220"/>
					<point x="0" y="-220"/>
				</spline>
			</segment>
		</feature>
		<feature stroked="true" filled="false" mirrored="false" static="true" zindex="-1">
			<segment id="hair_bun_strand_1" label="bun, a strand wound round it" color="line:0x3B2A20" width="2" alpha="0.35">
				<spline type="cubicbezier">
					<point x="-34" y="-284"/>
					<point x="-14" y="-300"/>
					<point x="22" y="-298"/>
					<point x="36" y="-276"/>
				</spline>
			</segment>
			<segment id="hair_bun_strand_2" label="bun, another strand" color="line:0x3B2A20" width="2" alpha="0.35">
				<spline type="cubicbezier">
					<point x="-38" y="-262"/>
					<point x="-22" y="-282"/>
					<point x="12" y="-286"/>
					<point x="30" y="-262"/>
				</spline>
			</segment>
		</feature>
		<overlay id="hair_bun" url="styles/hair-bun" x="-176" y="-256" width="352" height="222" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<style kind="hair" id="buzz" label="buzz cut">
		<overlay id="hair_buzz" url="styles/hair-buzz" x="-172" y="-242" width="344" height="208" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<style kind="hair" id="bob" label="bob with a fringe">
		<overlay id="hair_bob" url="styles/hair-bob" x="-214" y="-266" width="428" height="446" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<style kind="hair" id="afro" label="afro">
		<overlay id="hair_afro" url="styles/hair-afro" x="-268" y="-354" width="536" height="382" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<style kind="hair" id="ponytail" label="high ponytail">
		<!-- behind the head: the tail, over the crown and down the face's left (the viewer's right) -->
		<feature stroked="true" filled="true" mirrored="false" static="true" zindex="-1">
			<fill>
				<draw>
					<beginFill color="hair:0x5A3825" alpha="1"/>
					<drawRect x="30" y="-330" width="260" height="520"/>
					<endFill/>
				</draw>
			</fill>
			<segment id="hair_ponytail_over" label="ponytail, over the crown" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="66" y="-246"/>
					<point x="140" y="-290"/>
					<point x="226" y="-250"/>
					<point x="222" y="-150"/>
				</spline>
			</segment>
			<segment id="hair_ponytail_fall" label="ponytail, falling behind the head" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="222" y="-150"/>
					<point x="220" y="-70"/>
					<point x="234" y="20"/>
					<point x="214" y="96"/>
				</spline>
			</segment>
			<segment id="hair_ponytail_tip" label="ponytail, its tip" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="214" y="96"/>
					<point x="206" y="124"/>
					<point x="186" y="120"/>
					<point x="188" y="90"/>
				</spline>
			</segment>
			<segment id="hair_ponytail_back" label="ponytail, its inner side (behind the head)" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="188" y="90"/>
					<point x="186" y="30"/>
					<point x="172" y="-30"/>
					<point x="158" y="-100"/>
				</spline>
			</segment>
			<segment id="hair_ponytail_root" label="ponytail, at the band (behind the head)" color="line:0x3B2A20" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="158" y="-100"/>
					<point x="148" y="-170"/>
					<point x="110" y="-220"/>
					<point x="66" y="-246"/>
				</spline>
			</segment>
		</feature>
		<feature stroked="true" filled="false" mirrored="false" static="true" zindex="-1">
			<segment id="hair_ponytail_strand_1" label="ponytail, a strand" color="line:0x3B2A20" width="2" alpha="0.35">
				<spline type="cubicbezier">
					<point x="110" y="-262"/>
					<point x="170" y="-272"/>
					<point x="206" y="-226"/>
					<point x="204" y="-150"/>
				</spline>
			</segment>
			<segment id="hair_ponytail_strand_2" label="ponytail, another strand" color="line:0x3B2A20" width="2" alpha="0.35">
				<spline type="cubicbezier">
					<point x="204" y="-110"/>
					<point x="202" y="-40"/>
					<point x="214" y="30"/>
					<point x="202" y="92"/>
				</spline>
			</segment>
		</feature>
		<overlay id="hair_ponytail" url="styles/hair-ponytail" x="-176" y="-256" width="352" height="222" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>
	<style kind="hair" id="receding" label="short, receding">
		<overlay id="hair_receding" url="styles/hair-receding" x="-174" y="-252" width="348" height="222" scale="1" alpha="1" tint="hair:0x5A3825"/>
	</style>

	<!-- ============================================================== beards and moustaches
	     Features, not overlays: they move with the mouth. Each outline node carries the muscles
	     of the lip or jaw node beside it (the lower lip's outer edge, the mouth corner, the upper
	     lip), so the beard opens with the jaw and smiles with the corners; the nodes along the
	     jaw carry none and lie 2.5 units inside the head's outline. Zindex 1, after the head:
	     the wrinkles (chin crease, nasolabial folds), the nose and the mouth draw over them. -->
	<!-- A full beard: moustache, cheeks, jaw and chin in one mass, open around the mouth. Its
	     outline under the lower lip moves as the lower lip's outer edge does (the jaw, speech's jaw,
	     the lip's depressor and the chin's mentalis); beside the corners it moves as the corners do;
	     above the upper lip as the upper lip does, 8 units above its line; along the jaw it is fixed,
	     just inside the head's outline. Zindex 1, after the head: the wrinkles (chin crease,
	     nasolabial folds), the nose and the mouth draw over it. -->
	<style kind="beard" id="full" label="full beard">
		<feature stroked="true" filled="true" mirrored="true" zindex="1">
			<fill>
				<draw>
					<beginFill color="hair:0x5A3825" alpha="1"/>
					<drawRect x="-200" y="-60" width="400" height="310"/>
					<endFill/>
				</draw>
			</fill>
			<fill>
				<draw>
					<lineStyle thickness="1.6" color="line:0x3B2A20" alpha="0.22"/>
					<moveTo x="-150" y="0"/>
					<curveTo controlX="-154" controlY="40" anchorX="-148" anchorY="80"/>
					<moveTo x="-138" y="40"/>
					<curveTo controlX="-140" controlY="80" anchorX="-128" anchorY="120"/>
					<moveTo x="-118" y="76"/>
					<curveTo controlX="-116" controlY="110" anchorX="-104" anchorY="150"/>
					<moveTo x="-96" y="100"/>
					<curveTo controlX="-92" controlY="140" anchorX="-84" anchorY="178"/>
					<moveTo x="-74" y="120"/>
					<curveTo controlX="-72" controlY="160" anchorX="-62" anchorY="200"/>
					<moveTo x="-46" y="190"/>
					<curveTo controlX="-40" controlY="206" anchorX="-30" anchorY="218"/>
					<moveTo x="-12" y="196"/>
					<curveTo controlX="-10" controlY="210" anchorX="-6" anchorY="222"/>
					<moveTo x="12" y="196"/>
					<curveTo controlX="10" controlY="210" anchorX="6" anchorY="222"/>
					<moveTo x="46" y="190"/>
					<curveTo controlX="40" controlY="206" anchorX="30" anchorY="218"/>
					<moveTo x="74" y="120"/>
					<curveTo controlX="72" controlY="160" anchorX="62" anchorY="200"/>
					<moveTo x="96" y="100"/>
					<curveTo controlX="92" controlY="140" anchorX="84" anchorY="178"/>
					<moveTo x="118" y="76"/>
					<curveTo controlX="116" controlY="110" anchorX="104" anchorY="150"/>
					<moveTo x="138" y="40"/>
					<curveTo controlX="140" controlY="80" anchorX="128" anchorY="120"/>
					<moveTo x="150" y="0"/>
					<curveTo controlX="154" controlY="40" anchorX="148" anchorY="80"/>
					<moveTo x="-30" y="112"/>
					<curveTo controlX="-44" controlY="120" anchorX="-52" anchorY="130"/>
					<moveTo x="-12" y="112"/>
					<curveTo controlX="-20" controlY="124" anchorX="-24" anchorY="134"/>
					<moveTo x="30" y="112"/>
					<curveTo controlX="44" controlY="120" anchorX="52" anchorY="130"/>
					<moveTo x="12" y="112"/>
					<curveTo controlX="20" controlY="124" anchorX="24" anchorY="134"/>
				</draw>
			</fill>
			<segment id="beard_undernose" label="moustache, upper edge" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="0" y="105"/>
					<point x="-12" y="105"/>
					<point x="-26" y="102"/>
					<point x="-40" y="106"/>
				</spline>
				<addmuscle group="mouth" muscle="levator_labii" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.3"/>
			</segment>
			<segment id="beard_cheek_line" label="beard, upper edge on the cheek" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-40" y="106"/>
					<point x="-78" y="98"/>
					<point x="-132" y="58"/>
					<point x="-149" y="-28"/>
				</spline>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.4"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.15"/>
			</segment>
			<segment id="beard_sideburn" label="beard, top of the sideburn" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="line">
					<point x="-149" y="-28"/>
					<point x="-162.3" y="-28"/>
				</spline>
			</segment>
			<segment id="beard_edge_1" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-162.3" y="-28"/>
					<point x="-162.58" y="-1.38"/>
					<point x="-160.75" y="25.27"/>
					<point x="-156.97" y="50.32"/>
				</spline>
			</segment>
			<segment id="beard_edge_2" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-156.97" y="50.32"/>
					<point x="-154.18" y="69.1"/>
					<point x="-150.28" y="86.99"/>
					<point x="-145.17" y="103.74"/>
				</spline>
			</segment>
			<segment id="beard_edge_3" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-145.17" y="103.74"/>
					<point x="-140.08" y="120.51"/>
					<point x="-133.77" y="136.14"/>
					<point x="-126.12" y="150.35"/>
				</spline>
			</segment>
			<segment id="beard_edge_4" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-126.12" y="150.35"/>
					<point x="-112.39" y="173.09"/>
					<point x="-93.69" y="192.87"/>
					<point x="-72.01" y="206.95"/>
				</spline>
			</segment>
			<segment id="beard_edge_5" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-72.01" y="206.95"/>
					<point x="-50.33" y="221.09"/>
					<point x="-25.66" y="228"/>
					<point x="0" y="228"/>
				</spline>
			</segment>
			<segment id="beard_underlip" label="beard, under the lower lip (on its outer edge)" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="0" y="171"/>
					<point x="-8" y="171"/>
					<point x="-17" y="169.5"/>
					<point x="-25" y="165"/>
				</spline>
				<addmuscle group="mouth" muscle="jaw" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_labii" weight="0.85"/>
				<addmuscle group="mouth" muscle="mentalis" weight="1.1"/>
				<addmuscle group="mouth" muscle="jaw_speech" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="1" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="2" weight="0.95"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="3" weight="0.8"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.15"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.15"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="0.3"/>
			</segment>
			<segment id="beard_corner" label="beard, beside the mouth corner" color="line:0x3B2A20" width="2" alpha="0.45">
				<spline type="cubicbezier">
					<point x="-25" y="165"/>
					<point x="-44" y="168"/>
					<point x="-58" y="160"/>
					<point x="-63" y="142"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="0.4" maxwidth="2.2" endwidth="0.4" color="line:0x3B2A20" alpha="0.45"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="1" weight="0.63"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="2" weight="0.44"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="0" weight="0.85"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="1" weight="0.47"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="2" weight="0.26"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="0" weight="1.1"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.61"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="0.33"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.69"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="3" weight="0.45"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="0" weight="0.8"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.04"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.07"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.12"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="3" weight="1"/>
			</segment>
			<segment id="beard_overlip" label="moustache, lower edge" color="line:0x3B2A20" width="2" alpha="0.5">
				<spline type="cubicbezier">
					<point x="-63" y="142"/>
					<point x="-56" y="134"/>
					<point x="-16" y="139"/>
					<point x="0" y="139"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="0.6" maxwidth="2.4" endwidth="1.2" color="line:0x3B2A20" alpha="0.5"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.4"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.12"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.85"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.8"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.8"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="0.45"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.15"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.9"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="1"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="3" weight="1"/>
			</segment>
		</feature>
	</style>
	<!-- Stubble: the full beard's outline, the hair colour faint over the skin. -->
	<style kind="beard" id="stubble" label="stubble">
		<feature stroked="false" filled="true" mirrored="true" zindex="1">
			<fill>
				<draw>
					<beginFill color="hair:0x5A3825" alpha="0.3"/>
					<drawRect x="-200" y="-60" width="400" height="310"/>
					<endFill/>
				</draw>
			</fill>
			<segment id="stubble_undernose" label="moustache, upper edge" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="0" y="105"/>
					<point x="-12" y="105"/>
					<point x="-26" y="102"/>
					<point x="-40" y="106"/>
				</spline>
				<addmuscle group="mouth" muscle="levator_labii" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.3"/>
			</segment>
			<segment id="stubble_cheek_line" label="beard, upper edge on the cheek" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-40" y="106"/>
					<point x="-78" y="98"/>
					<point x="-132" y="58"/>
					<point x="-149" y="-28"/>
				</spline>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.4"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.15"/>
			</segment>
			<segment id="stubble_sideburn" label="beard, top of the sideburn" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="line">
					<point x="-149" y="-28"/>
					<point x="-162.3" y="-28"/>
				</spline>
			</segment>
			<segment id="stubble_edge_1" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-162.3" y="-28"/>
					<point x="-162.58" y="-1.38"/>
					<point x="-160.75" y="25.27"/>
					<point x="-156.97" y="50.32"/>
				</spline>
			</segment>
			<segment id="stubble_edge_2" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-156.97" y="50.32"/>
					<point x="-154.18" y="69.1"/>
					<point x="-150.28" y="86.99"/>
					<point x="-145.17" y="103.74"/>
				</spline>
			</segment>
			<segment id="stubble_edge_3" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-145.17" y="103.74"/>
					<point x="-140.08" y="120.51"/>
					<point x="-133.77" y="136.14"/>
					<point x="-126.12" y="150.35"/>
				</spline>
			</segment>
			<segment id="stubble_edge_4" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-126.12" y="150.35"/>
					<point x="-112.39" y="173.09"/>
					<point x="-93.69" y="192.87"/>
					<point x="-72.01" y="206.95"/>
				</spline>
			</segment>
			<segment id="stubble_edge_5" label="beard, along the cheek and jaw" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-72.01" y="206.95"/>
					<point x="-50.33" y="221.09"/>
					<point x="-25.66" y="228"/>
					<point x="0" y="228"/>
				</spline>
			</segment>
			<segment id="stubble_underlip" label="beard, under the lower lip (on its outer edge)" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="0" y="171"/>
					<point x="-8" y="171"/>
					<point x="-17" y="169.5"/>
					<point x="-25" y="165"/>
				</spline>
				<addmuscle group="mouth" muscle="jaw" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_labii" weight="0.85"/>
				<addmuscle group="mouth" muscle="mentalis" weight="1.1"/>
				<addmuscle group="mouth" muscle="jaw_speech" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="1" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="2" weight="0.95"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="3" weight="0.8"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.15"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.15"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="0.3"/>
			</segment>
			<segment id="stubble_corner" label="beard, beside the mouth corner" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-25" y="165"/>
					<point x="-44" y="168"/>
					<point x="-58" y="160"/>
					<point x="-63" y="142"/>
				</spline>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="1" weight="0.63"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="2" weight="0.44"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="0" weight="0.85"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="1" weight="0.47"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="2" weight="0.26"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="0" weight="1.1"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.61"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="0.33"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.69"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="3" weight="0.45"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="0" weight="0.8"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.04"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.07"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.12"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="3" weight="1"/>
			</segment>
			<segment id="stubble_overlip" label="moustache, lower edge" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="-63" y="142"/>
					<point x="-56" y="134"/>
					<point x="-16" y="139"/>
					<point x="0" y="139"/>
				</spline>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.4"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.12"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.85"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.8"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.8"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="0.45"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.15"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.9"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="1"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="3" weight="1"/>
			</segment>
		</feature>
	</style>
	<!-- A goatee joined to a moustache around the mouth; the cheeks and the jaw stay bare. -->
	<style kind="beard" id="goatee" label="goatee and moustache">
		<feature stroked="true" filled="true" mirrored="true" zindex="1">
			<fill>
				<draw>
					<beginFill color="hair:0x5A3825" alpha="1"/>
					<drawRect x="-110" y="80" width="220" height="170"/>
					<endFill/>
				</draw>
			</fill>
			<fill>
				<draw>
					<lineStyle thickness="1.6" color="line:0x3B2A20" alpha="0.22"/>
					<moveTo x="-46" y="190"/>
					<curveTo controlX="-40" controlY="206" anchorX="-30" anchorY="218"/>
					<moveTo x="-12" y="196"/>
					<curveTo controlX="-10" controlY="210" anchorX="-6" anchorY="222"/>
					<moveTo x="12" y="196"/>
					<curveTo controlX="10" controlY="210" anchorX="6" anchorY="222"/>
					<moveTo x="46" y="190"/>
					<curveTo controlX="40" controlY="206" anchorX="30" anchorY="218"/>
					<moveTo x="-30" y="112"/>
					<curveTo controlX="-44" controlY="120" anchorX="-52" anchorY="130"/>
					<moveTo x="-12" y="112"/>
					<curveTo controlX="-20" controlY="124" anchorX="-24" anchorY="134"/>
					<moveTo x="30" y="112"/>
					<curveTo controlX="44" controlY="120" anchorX="52" anchorY="130"/>
					<moveTo x="12" y="112"/>
					<curveTo controlX="20" controlY="124" anchorX="24" anchorY="134"/>
				</draw>
			</fill>
			<segment id="goatee_undernose" label="moustache, upper edge" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="0" y="105"/>
					<point x="-12" y="105"/>
					<point x="-26" y="102"/>
					<point x="-34" y="108"/>
				</spline>
				<addmuscle group="mouth" muscle="levator_labii" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.3"/>
			</segment>
			<segment id="goatee_side" label="goatee, outer edge beside the mouth" color="line:0x3B2A20" width="2" alpha="0.35">
				<spline type="cubicbezier">
					<point x="-34" y="108"/>
					<point x="-62" y="112"/>
					<point x="-76" y="150"/>
					<point x="-66" y="184"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="0.3" maxwidth="1.8" endwidth="0.6" color="line:0x3B2A20" alpha="0.35"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.05"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.06"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.03"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.45"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.5"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="0.45"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="2" weight="0.5"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.45"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="2" weight="0.5"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.45"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="2" weight="0.5"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="1" weight="0.11"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="2" weight="0.13"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="0.06"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.45"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="2" weight="0.5"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.2"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="2" weight="0.23"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="3" weight="0.11"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.45"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.5"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="0.25"/>
			</segment>
			<segment id="goatee_chin" label="goatee, lower edge on the chin" color="line:0x3B2A20" width="2" alpha="0.35">
				<spline type="cubicbezier">
					<point x="-66" y="184"/>
					<point x="-58" y="210"/>
					<point x="-34" y="223"/>
					<point x="0" y="223"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="0.6" maxwidth="1.8" endwidth="1.8" color="line:0x3B2A20" alpha="0.35"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.03"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="0.06"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="0.11"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="0.25"/>
			</segment>
			<segment id="goatee_underlip" label="beard, under the lower lip (on its outer edge)" color="line:0x3B2A20" width="1" alpha="0">
				<spline type="cubicbezier">
					<point x="0" y="171"/>
					<point x="-8" y="171"/>
					<point x="-17" y="169.5"/>
					<point x="-25" y="165"/>
				</spline>
				<addmuscle group="mouth" muscle="jaw" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_labii" weight="0.85"/>
				<addmuscle group="mouth" muscle="mentalis" weight="1.1"/>
				<addmuscle group="mouth" muscle="jaw_speech" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="1" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="2" weight="0.95"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="3" weight="0.8"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.15"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.15"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="0.3"/>
			</segment>
			<segment id="goatee_corner" label="beard, beside the mouth corner" color="line:0x3B2A20" width="2" alpha="0.45">
				<spline type="cubicbezier">
					<point x="-25" y="165"/>
					<point x="-44" y="168"/>
					<point x="-58" y="160"/>
					<point x="-63" y="142"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="0.4" maxwidth="2.2" endwidth="0.4" color="line:0x3B2A20" alpha="0.45"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="1" weight="0.63"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="2" weight="0.44"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="0" weight="0.85"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="1" weight="0.47"/>
				<addmuscle group="mouth" muscle="depressor_labii" nodenum="2" weight="0.26"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="0" weight="1.1"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.61"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="0.33"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.69"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="3" weight="0.45"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris_marginalis" nodenum="0" weight="0.8"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.04"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.07"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.12"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="2" weight="0.55"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="3" weight="1"/>
			</segment>
			<segment id="goatee_overlip" label="moustache, lower edge" color="line:0x3B2A20" width="2" alpha="0.5">
				<spline type="cubicbezier">
					<point x="-63" y="142"/>
					<point x="-56" y="134"/>
					<point x="-16" y="139"/>
					<point x="0" y="139"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="0.6" maxwidth="2.4" endwidth="1.2" color="line:0x3B2A20" alpha="0.5"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.4"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.12"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.85"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.8"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.8"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="0.45"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.15"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.9"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="1"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="3" weight="1"/>
			</segment>
		</feature>
	</style>
	<!-- A moustache over the upper lip, its tips just past the mouth corners, which it follows. -->
	<style kind="beard" id="moustache" label="moustache">
		<feature stroked="true" filled="true" mirrored="true" zindex="1">
			<fill>
				<draw>
					<beginFill color="hair:0x5A3825" alpha="1"/>
					<drawRect x="-100" y="80" width="200" height="90"/>
					<endFill/>
				</draw>
			</fill>
			<fill>
				<draw>
					<lineStyle thickness="1.6" color="line:0x3B2A20" alpha="0.22"/>
					<moveTo x="-30" y="112"/>
					<curveTo controlX="-44" controlY="120" anchorX="-52" anchorY="130"/>
					<moveTo x="-12" y="112"/>
					<curveTo controlX="-20" controlY="124" anchorX="-24" anchorY="134"/>
					<moveTo x="30" y="112"/>
					<curveTo controlX="44" controlY="120" anchorX="52" anchorY="130"/>
					<moveTo x="12" y="112"/>
					<curveTo controlX="20" controlY="124" anchorX="24" anchorY="134"/>
				</draw>
			</fill>
			<segment id="moustache_top" label="moustache, upper edge" color="line:0x3B2A20" width="2" alpha="0.4">
				<spline type="cubicbezier">
					<point x="0" y="105"/>
					<point x="-14" y="105"/>
					<point x="-44" y="103"/>
					<point x="-63" y="142"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="1.2" maxwidth="2" endwidth="0.6" color="line:0x3B2A20" alpha="0.4"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.3"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.34"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.12"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="2" weight="0.6"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="2" weight="0.3"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="2" weight="0.3"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="2" weight="0.3"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="2" weight="0.07"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="3" weight="0.25"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="2" weight="0.3"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="3" weight="1"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="2" weight="0.14"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="3" weight="0.45"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="2" weight="0.3"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="3" weight="1"/>
			</segment>
			<segment id="moustache_overlip" label="moustache, lower edge" color="line:0x3B2A20" width="2" alpha="0.55">
				<spline type="cubicbezier">
					<point x="-63" y="142"/>
					<point x="-56" y="134"/>
					<point x="-16" y="139"/>
					<point x="0" y="139"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="0.6" maxwidth="2.4" endwidth="1.2" color="line:0x3B2A20" alpha="0.55"/>
				</strokestyle>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="zygomaticus_major" nodenum="1" weight="0.4"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="risorius" nodenum="1" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="depressor_anguli_oris" nodenum="1" weight="0.3"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="0" weight="0.12"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="1" weight="0.85"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="2" weight="0.8"/>
				<addmuscle group="mouth" muscle="levator_labii" nodenum="3" weight="0.8"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="orbicularis_oris" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw" nodenum="0" weight="0.25"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="buccinator" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="0" weight="0.45"/>
				<addmuscle group="mouth" muscle="jaw_speech" nodenum="1" weight="0.15"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="0" weight="1"/>
				<addmuscle group="mouth" muscle="incisivus_labii" nodenum="1" weight="0.9"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="1" weight="0.5"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="2" weight="1"/>
				<addmuscle group="mouth" muscle="mentalis" nodenum="3" weight="1"/>
			</segment>
		</feature>
	</style>

	<!-- ============================================================== glasses
	     Static features at zindex 6, after the eyes and before the brows (7), which draw over
	     the rims when they come down. Each pair: the rims as a filled feature (a faint lens
	     tint and a glint, so the eyes read through them) and the bridge and the arms. -->
	<!-- Round glasses: thin wire rims around the eyes, below the brows at rest; static. The brows (zindex 7) draw over the rims when they come down. -->
	<style kind="glasses" id="round" label="round glasses">
		<feature stroked="true" filled="true" mirrored="true" static="true" zindex="6">
			<fill>
				<draw>
					<beginFill color="0xE8F1F8" alpha="0.16"/>
					<drawRect x="-140" y="-60" width="280" height="125"/>
					<endFill/>
					<lineStyle thickness="2.5" color="0xFFFFFF" alpha="0.55"/>
					<moveTo x="-92" y="-6"/>
					<curveTo controlX="-88" controlY="-18" anchorX="-76" anchorY="-22"/>
					<moveTo x="36" y="-6"/>
					<curveTo controlX="40" controlY="-18" anchorX="52" anchorY="-22"/>
				</draw>
			</fill>
			<segment id="round_rim_1" label="round glasses, rim" color="frame:0x2E2A28" width="3.2" alpha="1">
				<spline type="cubicbezier">
					<point x="-29" y="4"/>
					<point x="-29" y="-14.78"/>
					<point x="-44.67" y="-30"/>
					<point x="-64" y="-30"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.2" maxwidth="3.2" endwidth="3.2" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="round_rim_2" label="round glasses, rim" color="frame:0x2E2A28" width="3.2" alpha="1">
				<spline type="cubicbezier">
					<point x="-64" y="-30"/>
					<point x="-83.33" y="-30"/>
					<point x="-99" y="-14.78"/>
					<point x="-99" y="4"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.2" maxwidth="3.2" endwidth="3.2" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="round_rim_3" label="round glasses, rim" color="frame:0x2E2A28" width="3.2" alpha="1">
				<spline type="cubicbezier">
					<point x="-99" y="4"/>
					<point x="-99" y="22.78"/>
					<point x="-83.33" y="38"/>
					<point x="-64" y="38"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.2" maxwidth="3.2" endwidth="3.2" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="round_rim_4" label="round glasses, rim" color="frame:0x2E2A28" width="3.2" alpha="1">
				<spline type="cubicbezier">
					<point x="-64" y="38"/>
					<point x="-44.67" y="38"/>
					<point x="-29" y="22.78"/>
					<point x="-29" y="4"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.2" maxwidth="3.2" endwidth="3.2" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
		</feature>
		<feature stroked="true" filled="false" mirrored="true" static="true" zindex="6">
			<segment id="round_bridge" label="round glasses, bridge" color="frame:0x2E2A28" width="3.2" alpha="1">
				<spline type="cubicbezier">
					<point x="-29" y="-2"/>
					<point x="-20" y="-12"/>
					<point x="-8" y="-12"/>
					<point x="0" y="-12"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.2" maxwidth="3.2" endwidth="3.2" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="round_arm" label="round glasses, arm to the ear" color="frame:0x2E2A28" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="-99" y="-2"/>
					<point x="-130" y="-6"/>
					<point x="-150" y="-6"/>
					<point x="-164" y="-6"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.5" maxwidth="3.5" endwidth="3" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
		</feature>
	</style>
	<!-- Rectangular glasses: a heavier frame with rounded corners; static. -->
	<style kind="glasses" id="rectangular" label="rectangular glasses">
		<feature stroked="true" filled="true" mirrored="true" static="true" zindex="6">
			<fill>
				<draw>
					<beginFill color="0xE8F1F8" alpha="0.16"/>
					<drawRect x="-140" y="-60" width="280" height="125"/>
					<endFill/>
					<lineStyle thickness="2.5" color="0xFFFFFF" alpha="0.55"/>
					<moveTo x="-92" y="-6"/>
					<curveTo controlX="-88" controlY="-18" anchorX="-76" anchorY="-22"/>
					<moveTo x="36" y="-6"/>
					<curveTo controlX="40" controlY="-18" anchorX="52" anchorY="-22"/>
				</draw>
			</fill>
			<segment id="rectangular_rim_1" label="rectangular glasses, rim" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-24" y="-14"/>
					<point x="-24" y="-19.52"/>
					<point x="-28.48" y="-24"/>
					<point x="-34" y="-24"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="rectangular_rim_2" label="rectangular glasses, rim" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-34" y="-24"/>
					<point x="-44" y="-24"/>
					<point x="-88" y="-24"/>
					<point x="-98" y="-24"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="rectangular_rim_3" label="rectangular glasses, rim" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-98" y="-24"/>
					<point x="-103.52" y="-24"/>
					<point x="-108" y="-19.52"/>
					<point x="-108" y="-14"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="rectangular_rim_4" label="rectangular glasses, rim" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-108" y="-14"/>
					<point x="-108" y="-6"/>
					<point x="-104" y="25.52"/>
					<point x="-98" y="30"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="rectangular_rim_5" label="rectangular glasses, rim" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-98" y="30"/>
					<point x="-88" y="30"/>
					<point x="-44" y="30"/>
					<point x="-34" y="30"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="rectangular_rim_6" label="rectangular glasses, rim" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-34" y="30"/>
					<point x="-28.48" y="30"/>
					<point x="-24" y="25.52"/>
					<point x="-24" y="20"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="rectangular_rim_7" label="rectangular glasses, rim" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-24" y="20"/>
					<point x="-24" y="12"/>
					<point x="-24" y="-6"/>
					<point x="-24" y="-14"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
		</feature>
		<feature stroked="true" filled="false" mirrored="true" static="true" zindex="6">
			<segment id="rectangular_bridge" label="rectangular glasses, bridge" color="frame:0x2E2A28" width="5" alpha="1">
				<spline type="cubicbezier">
					<point x="-24" y="-4"/>
					<point x="-17" y="-10"/>
					<point x="-8" y="-10"/>
					<point x="0" y="-10"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="5" maxwidth="5" endwidth="5" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="rectangular_arm" label="rectangular glasses, arm to the ear" color="frame:0x2E2A28" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="-108" y="-10"/>
					<point x="-130" y="-10"/>
					<point x="-150" y="-9"/>
					<point x="-164" y="-8"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.5" maxwidth="3.5" endwidth="3" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
		</feature>
	</style>
	<!-- Cat-eye glasses: the upper rim sweeps up and out to a point past the outer eye corner, heavier on top; static. -->
	<style kind="glasses" id="cat_eye" label="cat-eye glasses">
		<feature stroked="true" filled="true" mirrored="true" static="true" zindex="6">
			<fill>
				<draw>
					<beginFill color="0xE8F1F8" alpha="0.16"/>
					<drawRect x="-140" y="-60" width="280" height="125"/>
					<endFill/>
					<lineStyle thickness="2.5" color="0xFFFFFF" alpha="0.55"/>
					<moveTo x="-92" y="-6"/>
					<curveTo controlX="-88" controlY="-18" anchorX="-76" anchorY="-22"/>
					<moveTo x="36" y="-6"/>
					<curveTo controlX="40" controlY="-18" anchorX="52" anchorY="-22"/>
				</draw>
			</fill>
			<segment id="cat_eye_rim_1" label="cat-eye glasses, rim" color="frame:0x2E2A28" width="6" alpha="1">
				<spline type="cubicbezier">
					<point x="-26" y="-2"/>
					<point x="-24" y="-18"/>
					<point x="-40" y="-24"/>
					<point x="-62" y="-24"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="4" maxwidth="6.5" endwidth="7" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="cat_eye_rim_2" label="cat-eye glasses, rim" color="frame:0x2E2A28" width="6" alpha="1">
				<spline type="cubicbezier">
					<point x="-62" y="-24"/>
					<point x="-84" y="-24"/>
					<point x="-104" y="-28"/>
					<point x="-116" y="-32"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="4" maxwidth="6.5" endwidth="7" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="cat_eye_rim_3" label="cat-eye glasses, rim" color="frame:0x2E2A28" width="4" alpha="1">
				<spline type="cubicbezier">
					<point x="-116" y="-32"/>
					<point x="-114" y="-16"/>
					<point x="-104" y="10"/>
					<point x="-88" y="24"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="7" maxwidth="4" endwidth="3" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="cat_eye_rim_4" label="cat-eye glasses, rim" color="frame:0x2E2A28" width="3" alpha="1">
				<spline type="cubicbezier">
					<point x="-88" y="24"/>
					<point x="-72" y="38"/>
					<point x="-42" y="36"/>
					<point x="-32" y="24"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3" maxwidth="3" endwidth="3" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="cat_eye_rim_5" label="cat-eye glasses, rim" color="frame:0x2E2A28" width="3" alpha="1">
				<spline type="cubicbezier">
					<point x="-32" y="24"/>
					<point x="-26" y="16"/>
					<point x="-27" y="8"/>
					<point x="-26" y="-2"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3" maxwidth="3" endwidth="3" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
		</feature>
		<feature stroked="true" filled="false" mirrored="true" static="true" zindex="6">
			<segment id="cat_eye_bridge" label="cat-eye glasses, bridge" color="frame:0x2E2A28" width="4" alpha="1">
				<spline type="cubicbezier">
					<point x="-26" y="-4"/>
					<point x="-18" y="-12"/>
					<point x="-8" y="-12"/>
					<point x="0" y="-12"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="4" maxwidth="4" endwidth="4" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
			<segment id="cat_eye_arm" label="cat-eye glasses, arm to the ear" color="frame:0x2E2A28" width="3.5" alpha="1">
				<spline type="cubicbezier">
					<point x="-114" y="-26"/>
					<point x="-135" y="-22"/>
					<point x="-152" y="-18"/>
					<point x="-164" y="-14"/>
				</spline>
				<strokestyle type="brush">
					<values startwidth="3.5" maxwidth="3.5" endwidth="3" color="frame:0x2E2A28" alpha="1"/>
				</strokestyle>
			</segment>
		</feature>
	</style>
</facedata>
