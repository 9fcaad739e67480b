<?xml version="1.0" encoding="UTF-8"?>
<!--
  grimace-face built-in face, file 7: the identity morphs (an extension; needs features.xml and
  muscles.xml). Each <morph> is one continuous parameter of who the face is: at value v every
  move adds v × its displacement to the neutral face, and 0 is the face as drawn. Ranges are
  -1..1 (age 0..1); at either end the face is still a plausible person.

  Rules kept by every morph, so every emotion, action and viseme still works on the new face:
  - a node moves with everything drawn on it: wrinkles beside it, the fills clipped to it, the
    muscles that pull it (a muscle moved whole pulls the same way; a muscle's end moved alone
    changes how far it pulls);
  - the lids: whatever moves the upper lid's control points (nodes 1 and 2) down by d1 and d2
    shortens the closing muscle (orbicularis_oculi_palpebralis, weights 0.8333 and 0.9857) by
    d1 / 0.8333 = d2 / 0.9857, so a blink still lands where it did: the lids meet, never cross;
  - the left half (x < 0) is given, the mirror follows; nodes on the midline move only in y.
-->
<facedata>
	<!-- ============================================================== face shape -->

	<!-- wider (+1) or narrower (-1) head: the sides, the ears and the hair with them -->
	<morph id="face_width" label="face width" min="-1" max="1">
		<move segment="head_crown" node="1" dx="-6" dy="0"/>
		<move segment="head_crown" node="2" dx="-14" dy="0"/>
		<move segment="head_crown" node="3" dx="-14" dy="0"/>
		<move segment="head_cheek" node="1" dx="-14" dy="0"/>
		<move segment="head_cheek" node="2" dx="-13" dy="0"/>
		<move segment="head_cheek" node="3" dx="-10" dy="0"/>
		<move segment="ear_rim" node="0" dx="-14" dy="0"/>
		<move segment="ear_rim" node="1" dx="-14" dy="0"/>
		<move segment="ear_rim" node="2" dx="-14" dy="0"/>
		<move segment="ear_rim" node="3" dx="-14" dy="0"/>
		<move segment="ear_fold" node="0" dx="-14" dy="0"/>
		<move segment="ear_fold" node="1" dx="-14" dy="0"/>
		<move segment="ear_fold" node="2" dx="-14" dy="0"/>
		<move segment="ear_fold" node="3" dx="-14" dy="0"/>
		<move fill="ear_skin" dx="-14" dy="0" grow="0"/>
		<!-- the cheek wrinkles: the folds and crow's feet reach a little further on a wider face -->
		<move segment="wr_nasolabial" node="2" dx="-1.5" dy="0"/>
		<move segment="wr_nasolabial" node="3" dx="-2" dy="0"/>
		<move muscle="nasolabial_folds" dx="-1.5" dy="0"/>
		<move segment="wr_crowsfeet_1" node="2" dx="-2" dy="0"/>
		<move segment="wr_crowsfeet_2" node="2" dx="-2" dy="0"/>
		<move segment="wr_crowsfeet_3" node="2" dx="-2" dy="0"/>
	</morph>

	<!-- a broad, square jaw (+1) or a narrow, tapered one (-1): the jaw's corner and its two
	     neighbouring control points move together, so the outline stays smooth there -->
	<morph id="jaw" label="jaw" min="-1" max="1">
		<move segment="head_cheek" node="2" dx="-5" dy="0"/>
		<move segment="head_cheek" node="3" dx="-9" dy="3"/>
		<move segment="head_jaw" node="1" dx="-11" dy="0"/>
		<move segment="head_jaw" node="2" dx="0" dy="-0.73"/>
	</morph>

	<!-- a longer, stronger chin (+1) or a short one (-1): the chin creases move with it -->
	<morph id="chin" label="chin" min="-1" max="1">
		<move segment="head_jaw" node="1" dx="0" dy="0"/>
		<move segment="head_jaw" node="2" dx="0" dy="9.5"/>
		<move segment="head_jaw" node="3" dx="0" dy="10"/>
		<move segment="wr_chin" node="0" dx="0" dy="4"/>
		<move segment="wr_chin" node="1" dx="0" dy="4"/>
		<move segment="wr_chin" node="2" dx="0" dy="4"/>
		<move segment="wr_chin" node="3" dx="0" dy="3"/>
		<move segment="wr_dimple" node="0" dx="0" dy="7"/>
		<move segment="wr_dimple" node="1" dx="0" dy="7"/>
		<move segment="wr_dimple" node="2" dx="0" dy="7"/>
		<move muscle="chin_dimples" dx="0" dy="5"/>
		<move muscle="mentalis" dx="0" dy="4"/>
		<move muscle="jaw" point="1" dx="0" dy="8.83"/>
		<move muscle="jaw_speech" point="1" dx="0" dy="8.83"/>
	</morph>

	<!-- full, round cheeks (+1) or hollow ones (-1). The cheek's control points move along the
	     outline's tangents at the temple and the jaw's corner, so neither gets a corner -->
	<morph id="cheeks" label="cheek fullness" min="-1" max="1">
		<move segment="head_cheek" node="1" dx="0" dy="12"/>
		<move segment="head_cheek" node="2" dx="-7" dy="-13"/>
		<move segment="wr_nasolabial" node="1" dx="-1.5" dy="0"/>
		<move segment="wr_nasolabial" node="2" dx="-2" dy="0"/>
	</morph>

	<!-- a high (+1) or low (-1) forehead: the crown and the hair go up or down, the forehead
	     lines spread or close up over the brows -->
	<morph id="forehead" label="forehead height" min="-1" max="1">
		<move segment="head_crown" node="0" dx="0" dy="-14"/>
		<move segment="head_crown" node="1" dx="0" dy="-14"/>
		<move segment="head_crown" node="2" dx="0" dy="-6"/>
		<move segment="wr_forehead_1" node="0" dx="0" dy="-2"/>
		<move segment="wr_forehead_1" node="1" dx="0" dy="-2"/>
		<move segment="wr_forehead_1" node="2" dx="0" dy="-2"/>
		<move segment="wr_forehead_1" node="3" dx="0" dy="-2"/>
		<move segment="wr_forehead_2" node="0" dx="0" dy="-5"/>
		<move segment="wr_forehead_2" node="1" dx="0" dy="-5"/>
		<move segment="wr_forehead_2" node="2" dx="0" dy="-5"/>
		<move segment="wr_forehead_2" node="3" dx="0" dy="-5"/>
		<move segment="wr_forehead_3" node="0" dx="0" dy="-8"/>
		<move segment="wr_forehead_3" node="1" dx="0" dy="-8"/>
		<move segment="wr_forehead_3" node="2" dx="0" dy="-8"/>
		<move segment="wr_forehead_3" node="3" dx="0" dy="-8"/>
		<move muscle="forehead_lines" dx="0" dy="-5"/>
		<move overlay="hair" dx="0" dy="-14" dwidth="0" dheight="0"/>
	</morph>

	<!-- ============================================================== eyes -->

	<!-- bigger (+1) or smaller (-1) eyes: each eye scaled by 12 % about its centre (-64, 0),
	     with the lid muscles' travel (so a blink still closes exactly), the gaze's reach and the
	     wrinkles around it; the iris grows less than the eye (irises vary little) -->
	<morph id="eye_size" label="eye size" min="-1" max="1">
		<move segment="lid_upper" node="0" dx="-4.08" dy="0.24"/>
		<move segment="lid_upper" node="1" dx="-2.88" dy="-2.64"/>
		<move segment="lid_upper" node="2" dx="2.16" dy="-2.88"/>
		<move segment="lid_upper" node="3" dx="4.08" dy="0.6"/>
		<move segment="lid_lower" node="1" dx="2.4" dy="2.4"/>
		<move segment="lid_lower" node="2" dx="-2.4" dy="2.4"/>
		<move muscle="levator_palpebrae" point="0" dx="0" dy="2.88"/>
		<move muscle="levator_palpebrae" point="1" dx="0" dy="-2.4"/>
		<move muscle="levator_palpebrae" point="2" dx="0" dy="-3.52"/>
		<move muscle="levator_palpebrae" point="3" dx="0" dy="-4.32"/>
		<move muscle="orbicularis_oculi_palpebralis" point="0" dx="0" dy="-2.64"/>
		<move muscle="orbicularis_oculi_palpebralis" point="1" dx="0" dy="2.4"/>
		<move muscle="orbicularis_oculi" point="0" dx="0" dy="2.64"/>
		<move muscle="orbicularis_oculi" point="1" dx="0" dy="-0.24"/>
		<move muscle="rectus_medialis" point="1" dx="1.32" dy="0"/>
		<move muscle="rectus_lateralis" point="1" dx="-1.32" dy="0"/>
		<move muscle="rectus_superior" point="1" dx="0" dy="-0.96"/>
		<move muscle="rectus_inferior" point="1" dx="0" dy="0.66"/>
		<move fill="iris" dx="0" dy="0" grow="0.05"/>
		<move segment="wr_crowsfeet_1" node="0" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_1" node="1" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_1" node="2" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_2" node="0" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_2" node="1" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_2" node="2" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_3" node="0" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_3" node="1" dx="-4" dy="0"/>
		<move segment="wr_crowsfeet_3" node="2" dx="-4" dy="0"/>
		<move muscle="crows_feet" dx="-4" dy="0"/>
		<move segment="wr_lowerlid" node="0" dx="2.4" dy="3"/>
		<move segment="wr_lowerlid" node="1" dx="1.1" dy="3"/>
		<move segment="wr_lowerlid" node="2" dx="-1.3" dy="3"/>
		<move segment="wr_lowerlid" node="3" dx="-2.9" dy="3"/>
		<move muscle="lowerlid_lines" dx="0" dy="3"/>
	</morph>

	<!-- wide-set (+1) or close-set (-1) eyes: each eye moves out or in whole, with its muscles,
	     its iris and its wrinkles; the brows follow a little -->
	<morph id="eye_spacing" label="eye spacing" min="-1" max="1">
		<move segment="lid_upper" node="0" dx="-5" dy="0"/>
		<move segment="lid_upper" node="1" dx="-5" dy="0"/>
		<move segment="lid_upper" node="2" dx="-5" dy="0"/>
		<move segment="lid_upper" node="3" dx="-5" dy="0"/>
		<move segment="lid_lower" node="1" dx="-5" dy="0"/>
		<move segment="lid_lower" node="2" dx="-5" dy="0"/>
		<move muscle="levator_palpebrae" dx="-5" dy="0"/>
		<move muscle="orbicularis_oculi" dx="-5" dy="0"/>
		<move muscle="orbicularis_oculi_palpebralis" dx="-5" dy="0"/>
		<move muscle="rectus_medialis" dx="-5" dy="0"/>
		<move muscle="rectus_lateralis" dx="-5" dy="0"/>
		<move muscle="rectus_superior" dx="-5" dy="0"/>
		<move muscle="rectus_inferior" dx="-5" dy="0"/>
		<move fill="iris" dx="-5" dy="0" grow="0"/>
		<move segment="wr_crowsfeet_1" node="0" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_1" node="1" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_1" node="2" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_2" node="0" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_2" node="1" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_2" node="2" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_3" node="0" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_3" node="1" dx="-5" dy="0"/>
		<move segment="wr_crowsfeet_3" node="2" dx="-5" dy="0"/>
		<move muscle="crows_feet" dx="-5" dy="0"/>
		<move segment="wr_lowerlid" node="0" dx="-5" dy="0"/>
		<move segment="wr_lowerlid" node="1" dx="-5" dy="0"/>
		<move segment="wr_lowerlid" node="2" dx="-5" dy="0"/>
		<move segment="wr_lowerlid" node="3" dx="-5" dy="0"/>
		<move muscle="lowerlid_lines" dx="-5" dy="0"/>
		<move segment="brow_line" node="0" dx="-2" dy="0"/>
		<move segment="brow_line" node="1" dx="-2" dy="0"/>
		<move segment="brow_line" node="2" dx="-2" dy="0"/>
		<move segment="brow_line" node="3" dx="-2" dy="0"/>
	</morph>

	<!-- outer eye corners up (+1) or down (-1): each eye turned about a point near its inner
	     corner; the closing lids and the crow's feet turn with it -->
	<morph id="eye_tilt" label="eye tilt" min="-1" max="1">
		<move segment="lid_upper" node="0" dx="0" dy="-3.8"/>
		<move segment="lid_upper" node="1" dx="0" dy="-3"/>
		<move segment="lid_upper" node="2" dx="0" dy="0.3"/>
		<move segment="lid_upper" node="3" dx="0" dy="1.6"/>
		<move segment="lid_lower" node="1" dx="0" dy="0.5"/>
		<move segment="lid_lower" node="2" dx="0" dy="-2.7"/>
		<move segment="wr_crowsfeet_1" node="0" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_1" node="1" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_1" node="2" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_2" node="0" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_2" node="1" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_2" node="2" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_3" node="0" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_3" node="1" dx="0" dy="-3.5"/>
		<move segment="wr_crowsfeet_3" node="2" dx="0" dy="-3.5"/>
		<move muscle="crows_feet" dx="0" dy="-3.5"/>
		<move segment="wr_lowerlid" node="3" dx="0" dy="-2.5"/>
		<move segment="wr_lowerlid" node="2" dx="0" dy="-1"/>
	</morph>

	<!-- a heavier upper lid fold (+1: the lid lies lower and flatter over the iris, hooded) or a
	     lighter one (-1: a rounder, more open lid). The face draws no crease line of its own, so
	     the fold is the upper lid's curve; the closing muscle's travel changes with it -->
	<morph id="lid_fold" label="lid fold" min="-1" max="1">
		<move segment="lid_upper" node="1" dx="0" dy="3.8"/>
		<move segment="lid_upper" node="2" dx="0" dy="4.5"/>
		<move muscle="orbicularis_oculi_palpebralis" point="1" dx="0" dy="-4.56"/>
	</morph>

	<!-- ============================================================== brows -->

	<!-- bolder (+1) or finer (-1) brows. The brow is one brush stroke, and a morph cannot change
	     a brush's widths (the format moves nodes, not widths), so the nearest thing, by eye: the
	     same widths over a shorter, flatter line read as a heavy brow, over a longer, more
	     arched one as a fine, shaped brow -->
	<morph id="brow_thickness" label="brow thickness" min="-1" max="1">
		<move segment="brow_line" node="0" dx="-2" dy="0"/>
		<move segment="brow_line" node="1" dx="-1" dy="1.5"/>
		<move segment="brow_line" node="2" dx="2" dy="1.5"/>
		<move segment="brow_line" node="3" dx="6" dy="-1"/>
	</morph>

	<!-- arched (+1) or straight (-1) brows -->
	<morph id="brow_arch" label="brow arch" min="-1" max="1">
		<move segment="brow_line" node="0" dx="0" dy="1"/>
		<move segment="brow_line" node="1" dx="0" dy="-4"/>
		<move segment="brow_line" node="2" dx="0" dy="-5"/>
		<move segment="brow_line" node="3" dx="0" dy="2.5"/>
	</morph>

	<!-- high (+1) or low (-1) brows: the brow muscles move with them, the line between the
	     brows stretches or shortens at its top -->
	<morph id="brow_height" label="brow height" min="-1" max="1">
		<move segment="brow_line" node="0" dx="0" dy="-6"/>
		<move segment="brow_line" node="1" dx="0" dy="-6"/>
		<move segment="brow_line" node="2" dx="0" dy="-6"/>
		<move segment="brow_line" node="3" dx="0" dy="-6"/>
		<move muscle="frontalis_medial" dx="0" dy="-6"/>
		<move muscle="frontalis_lateral" dx="0" dy="-6"/>
		<move muscle="procerus" dx="0" dy="-6"/>
		<move muscle="corrugator" dx="0" dy="-6"/>
		<move segment="wr_glabella" node="0" dx="0" dy="-4"/>
		<move segment="wr_glabella" node="1" dx="0" dy="-2"/>
	</morph>

	<!-- ============================================================== nose -->

	<!-- a longer (+1) or shorter (-1) nose: its underside and wings go down, the bridge lines
	     lengthen -->
	<morph id="nose_length" label="nose length" min="-1" max="1">
		<move segment="nose_tip" node="0" dx="0" dy="7"/>
		<move segment="nose_tip" node="1" dx="0" dy="7"/>
		<move segment="nose_tip" node="2" dx="0" dy="7"/>
		<move segment="nose_tip" node="3" dx="0" dy="7"/>
		<move segment="nose_wing" node="1" dx="0" dy="6.5"/>
		<move segment="nose_wing" node="2" dx="0" dy="5.5"/>
		<move segment="nose_wing" node="3" dx="0" dy="5"/>
		<move segment="nose_side" node="1" dx="0" dy="3"/>
		<move segment="nose_side" node="2" dx="0" dy="5"/>
		<move segment="wr_nasolabial" node="0" dx="0" dy="4"/>
	</morph>

	<!-- a wider (+1) or narrower (-1) nose: the wings and the underside's sides -->
	<morph id="nose_width" label="nose width" min="-1" max="1">
		<move segment="nose_tip" node="1" dx="-1" dy="0"/>
		<move segment="nose_tip" node="2" dx="-3" dy="0"/>
		<move segment="nose_tip" node="3" dx="-4.5" dy="0"/>
		<move segment="nose_wing" node="1" dx="-5.5" dy="0"/>
		<move segment="nose_wing" node="2" dx="-5.5" dy="0"/>
		<move segment="nose_wing" node="3" dx="-3.5" dy="0"/>
		<move segment="nose_side" node="1" dx="-1" dy="0"/>
		<move segment="nose_side" node="2" dx="-2.5" dy="0"/>
		<move segment="wr_nasolabial" node="0" dx="-3" dy="0"/>
		<move segment="wr_nose_1" node="2" dx="-1.5" dy="0"/>
		<move segment="wr_nose_2" node="2" dx="-1.5" dy="0"/>
	</morph>

	<!-- a round, fuller tip that hangs a little lower (+1) or a fine, lifted one (-1) -->
	<morph id="nose_tip" label="nose tip" min="-1" max="1">
		<move segment="nose_tip" node="0" dx="0" dy="4"/>
		<move segment="nose_tip" node="1" dx="0" dy="4"/>
		<move segment="nose_tip" node="2" dx="-1.5" dy="2.5"/>
		<move segment="nose_wing" node="3" dx="0" dy="-1"/>
	</morph>

	<!-- ============================================================== mouth -->

	<!-- a wider (+1) or narrower (-1) mouth: the corners with the lips, the teeth, the creases
	     beside the corners and the muscles that pull the corners -->
	<morph id="mouth_width" label="mouth width" min="-1" max="1">
		<move segment="lip_upper" node="1" dx="-2" dy="0"/>
		<move segment="lip_upper" node="2" dx="-5" dy="0"/>
		<move segment="lip_upper" node="3" dx="-6" dy="0"/>
		<move segment="lip_lower" node="1" dx="-5" dy="0"/>
		<move segment="lip_lower" node="2" dx="-2" dy="0"/>
		<move segment="lip_lower_edge" node="1" dx="-1" dy="0"/>
		<move segment="lip_lower_edge" node="2" dx="-1.5" dy="0"/>
		<move fill="teeth_upper" dx="-6" dy="0" grow="0"/>
		<move fill="teeth_lower" dx="-6" dy="0" grow="0"/>
		<move segment="wr_corner_dimple" node="0" dx="-6" dy="0"/>
		<move segment="wr_corner_dimple" node="1" dx="-6" dy="0"/>
		<move segment="wr_corner_dimple" node="2" dx="-6" dy="0"/>
		<move muscle="corner_dimples" dx="-6" dy="0"/>
		<move segment="wr_nasolabial" node="2" dx="-2" dy="0"/>
		<move segment="wr_nasolabial" node="3" dx="-4" dy="0"/>
		<move muscle="zygomaticus_major" dx="-6" dy="0"/>
		<move muscle="risorius" dx="-6" dy="0"/>
		<move muscle="depressor_anguli_oris" dx="-6" dy="0"/>
		<move muscle="orbicularis_oris" point="0" dx="-6" dy="0"/>
		<move muscle="orbicularis_oris" point="1" dx="-4" dy="0"/>
		<move muscle="buccinator" dx="-6" dy="0"/>
		<move muscle="platysma" point="0" dx="-5" dy="0"/>
		<move muscle="platysma" point="1" dx="-6" dy="0"/>
		<move muscle="incisivus_labii" point="0" dx="-6" dy="0"/>
		<move muscle="incisivus_labii" point="1" dx="-3" dy="0"/>
		<move muscle="levator_labii" dx="-2" dy="0"/>
		<move muscle="depressor_labii" dx="-2" dy="0"/>
	</morph>

	<!-- fuller (+1) or thinner (-1) lips: the lower lip's outer edge lies lower, and the lip
	     tightener has more red to roll in -->
	<morph id="lip_fullness" label="lip fullness" min="-1" max="1">
		<move segment="lip_lower_edge" node="0" dx="0" dy="2.6"/>
		<move segment="lip_lower_edge" node="1" dx="-0.5" dy="2.6"/>
		<move segment="lip_lower_edge" node="2" dx="-1" dy="2.2"/>
		<move muscle="orbicularis_oris_marginalis" dx="0" dy="2.6"/>
	</morph>

	<!-- ============================================================== ears -->

	<!-- bigger, more outstanding ears (+1) or small, close ones (-1) -->
	<morph id="ears" label="ears" min="-1" max="1">
		<move segment="ear_rim" node="0" dx="0" dy="-4"/>
		<move segment="ear_rim" node="1" dx="-6" dy="-5"/>
		<move segment="ear_rim" node="2" dx="-7" dy="4"/>
		<move segment="ear_rim" node="3" dx="0" dy="5"/>
		<move segment="ear_fold" node="0" dx="0" dy="-3"/>
		<move segment="ear_fold" node="1" dx="-4" dy="-4"/>
		<move segment="ear_fold" node="2" dx="-4" dy="3"/>
		<move segment="ear_fold" node="3" dx="0" dy="4"/>
	</morph>

	<!-- ============================================================== age -->

	<!-- older (0..1): the forehead lines, the folds beside the nose, the crow's feet and the
	     cheek line under the eye show faintly at rest (their muscles' rest tension raised, so
	     nothing moves), the upper lids droop a little (the closing muscle's travel shortened
	     with them), the brows' outer ends and the cheeks sag, the lips thin, the nose and the
	     ear lobes lengthen a little -->
	<morph id="age" label="age" min="0" max="1">
		<tension muscle="forehead_lines" value="0.3"/>
		<tension muscle="nasolabial_folds" value="0.28"/>
		<tension muscle="crows_feet" value="0.25"/>
		<tension muscle="lowerlid_lines" value="0.22"/>
		<tension muscle="glabella_lines" value="0.12"/>
		<move segment="lid_upper" node="1" dx="0" dy="2.54"/>
		<move segment="lid_upper" node="2" dx="0" dy="3"/>
		<move muscle="orbicularis_oculi_palpebralis" point="1" dx="0" dy="-3.04"/>
		<move segment="brow_line" node="3" dx="0" dy="2"/>
		<move segment="head_cheek" node="3" dx="0" dy="4"/>
		<move segment="head_jaw" node="1" dx="1" dy="3"/>
		<move segment="lip_lower_edge" node="0" dx="0" dy="-1.5"/>
		<move segment="lip_lower_edge" node="1" dx="0" dy="-1.5"/>
		<move segment="lip_lower_edge" node="2" dx="0" dy="-1"/>
		<move segment="nose_tip" node="0" dx="0" dy="2"/>
		<move segment="nose_tip" node="1" dx="0" dy="2"/>
		<move segment="nose_tip" node="2" dx="0" dy="2"/>
		<move segment="nose_tip" node="3" dx="0" dy="2"/>
		<move segment="nose_wing" node="1" dx="0" dy="2"/>
		<move segment="nose_wing" node="2" dx="0" dy="1.5"/>
		<move segment="ear_rim" node="3" dx="0" dy="4"/>
		<move segment="ear_rim" node="2" dx="0" dy="3"/>
	</morph>
</facedata>
