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
    and raises the levator's closed end (point 0) by about 1.14 d2, so an emotion that lowers
    the lid (disgust, anger) lowers it as far as before, not further onto the lower lid;
  - the left half (x < 0) is given, the mirror follows; nodes on the midline move only in y.
-->
<facedata>
	<!-- ============================================================== face shape -->

	<!-- wider (+1) or narrower (-1) head: the sides, the ears and the cheek wrinkles with them.
	     The short hair's overlay gives no size (its picture would change if it did), so it
	     stays as it is; the hair styles that give one widen with the head -->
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
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="hair_long_back_top" node="0" dx="0" dy="-4.24"/>
		<move segment="hair_long_back_top" node="1" dx="-10.18" dy="-4.24"/>
		<move segment="hair_long_back_top" node="2" dx="-17.31" dy="2.55"/>
		<move segment="hair_long_back_top" node="3" dx="-17.31" dy="12.73"/>
		<move segment="hair_long_back_side" node="0" dx="-17.31" dy="12.73"/>
		<move segment="hair_long_back_side" node="1" dx="-17.31" dy="22.91"/>
		<move segment="hair_long_back_side" node="2" dx="-16.97" dy="31.39"/>
		<move segment="hair_long_back_side" node="3" dx="-16.63" dy="35.47"/>
		<move segment="hair_long_back_ends" node="0" dx="-16.63" dy="35.47"/>
		<move segment="hair_long_back_ends" node="1" dx="-12.73" dy="36.65"/>
		<move segment="hair_long_back_ends" node="2" dx="-5.09" dy="37.16"/>
		<move segment="hair_long_back_ends" node="3" dx="0" dy="37.16"/>
		<move overlay="hair_long" dx="-19.68" dy="-11.2" dwidth="39.37" dheight="48.02"/>
		<move overlay="hair_curly" dx="-19.68" dy="-12.39" dwidth="39.37" dheight="39.54"/>
		<move segment="hair_bun_top" node="0" dx="0" dy="-13.24"/>
		<move segment="hair_bun_top" node="1" dx="-2.55" dy="-13.24"/>
		<move segment="hair_bun_top" node="2" dx="-4.07" dy="-11.54"/>
		<move segment="hair_bun_top" node="3" dx="-4.07" dy="-9.5"/>
		<move segment="hair_bun_bottom" node="0" dx="-4.07" dy="-9.5"/>
		<move segment="hair_bun_bottom" node="1" dx="-4.07" dy="-7.47"/>
		<move segment="hair_bun_bottom" node="2" dx="-2.55" dy="-5.94"/>
		<move segment="hair_bun_bottom" node="3" dx="0" dy="-5.94"/>
		<move segment="hair_bun_strand_1" node="0" dx="-2.88" dy="-11.37"/>
		<move segment="hair_bun_strand_1" node="1" dx="-1.19" dy="-12.73"/>
		<move segment="hair_bun_strand_1" node="2" dx="1.87" dy="-12.56"/>
		<move segment="hair_bun_strand_1" node="3" dx="3.05" dy="-10.69"/>
		<move segment="hair_bun_strand_2" node="0" dx="-3.22" dy="-9.5"/>
		<move segment="hair_bun_strand_2" node="1" dx="-1.87" dy="-11.2"/>
		<move segment="hair_bun_strand_2" node="2" dx="1.02" dy="-11.54"/>
		<move segment="hair_bun_strand_2" node="3" dx="2.55" dy="-9.5"/>
		<move overlay="hair_bun" dx="-14.93" dy="-8.99" dwidth="29.87" dheight="18.84"/>
		<move overlay="hair_buzz" dx="-14.59" dy="-7.81" dwidth="29.19" dheight="17.65"/>
		<move overlay="hair_bob" dx="-18.16" dy="-9.84" dwidth="36.32" dheight="37.84"/>
		<move overlay="hair_afro" dx="-22.74" dy="-17.31" dwidth="45.48" dheight="32.41"/>
		<move segment="hair_ponytail_over" node="0" dx="5.6" dy="-8.15"/>
		<move segment="hair_ponytail_over" node="1" dx="11.88" dy="-11.88"/>
		<move segment="hair_ponytail_over" node="2" dx="19.18" dy="-8.48"/>
		<move segment="hair_ponytail_over" node="3" dx="18.84" dy="0"/>
		<move segment="hair_ponytail_fall" node="0" dx="18.84" dy="0"/>
		<move segment="hair_ponytail_fall" node="1" dx="18.67" dy="6.79"/>
		<move segment="hair_ponytail_fall" node="2" dx="19.85" dy="14.42"/>
		<move segment="hair_ponytail_fall" node="3" dx="18.16" dy="20.87"/>
		<move segment="hair_ponytail_tip" node="0" dx="18.16" dy="20.87"/>
		<move segment="hair_ponytail_tip" node="1" dx="17.48" dy="23.25"/>
		<move segment="hair_ponytail_tip" node="2" dx="15.78" dy="22.91"/>
		<move segment="hair_ponytail_tip" node="3" dx="15.95" dy="20.36"/>
		<move segment="hair_ponytail_back" node="0" dx="15.95" dy="20.36"/>
		<move segment="hair_ponytail_back" node="1" dx="15.78" dy="15.27"/>
		<move segment="hair_ponytail_back" node="2" dx="14.59" dy="10.18"/>
		<move segment="hair_ponytail_back" node="3" dx="13.41" dy="4.24"/>
		<move segment="hair_ponytail_root" node="0" dx="13.41" dy="4.24"/>
		<move segment="hair_ponytail_root" node="1" dx="12.56" dy="-1.7"/>
		<move segment="hair_ponytail_root" node="2" dx="9.33" dy="-5.94"/>
		<move segment="hair_ponytail_root" node="3" dx="5.6" dy="-8.15"/>
		<move segment="hair_ponytail_strand_1" node="0" dx="9.33" dy="-9.5"/>
		<move segment="hair_ponytail_strand_1" node="1" dx="14.42" dy="-10.35"/>
		<move segment="hair_ponytail_strand_1" node="2" dx="17.48" dy="-6.45"/>
		<move segment="hair_ponytail_strand_1" node="3" dx="17.31" dy="0"/>
		<move segment="hair_ponytail_strand_2" node="0" dx="17.31" dy="3.39"/>
		<move segment="hair_ponytail_strand_2" node="1" dx="17.14" dy="9.33"/>
		<move segment="hair_ponytail_strand_2" node="2" dx="18.16" dy="15.27"/>
		<move segment="hair_ponytail_strand_2" node="3" dx="17.14" dy="20.53"/>
		<move overlay="hair_ponytail" dx="-14.93" dy="-8.99" dwidth="29.87" dheight="18.84"/>
		<move overlay="hair_receding" dx="-14.76" dy="-8.65" dwidth="29.53" dheight="18.84"/>
		<move segment="beard_cheek_line" node="2" dx="-2.26" dy="0"/>
		<move segment="beard_cheek_line" node="3" dx="-8.17" dy="0"/>
		<move segment="beard_sideburn" node="0" dx="-8.17" dy="0"/>
		<move segment="beard_sideburn" node="1" dx="-14" dy="0"/>
		<move segment="beard_edge_1" node="0" dx="-14" dy="0"/>
		<move segment="beard_edge_1" node="1" dx="-13.94" dy="0"/>
		<move segment="beard_edge_1" node="2" dx="-13.75" dy="0"/>
		<move segment="beard_edge_1" node="3" dx="-13.46" dy="0"/>
		<move segment="beard_edge_2" node="0" dx="-13.46" dy="0"/>
		<move segment="beard_edge_2" node="1" dx="-13.13" dy="0"/>
		<move segment="beard_edge_2" node="2" dx="-12.7" dy="0"/>
		<move segment="beard_edge_2" node="3" dx="-12.19" dy="0"/>
		<move segment="beard_edge_3" node="0" dx="-12.19" dy="0"/>
		<move segment="beard_edge_3" node="1" dx="-11.57" dy="0"/>
		<move segment="beard_edge_3" node="2" dx="-10.84" dy="0"/>
		<move segment="beard_edge_3" node="3" dx="-10" dy="0"/>
		<move segment="beard_edge_4" node="0" dx="-10" dy="0"/>
		<move segment="beard_edge_4" node="1" dx="-5.79" dy="0"/>
		<move segment="beard_edge_4" node="2" dx="-2.96" dy="0"/>
		<move segment="beard_edge_4" node="3" dx="-1.25" dy="0"/>
		<move segment="beard_edge_5" node="0" dx="-1.25" dy="0"/>
		<move segment="beard_edge_5" node="1" dx="-0.37" dy="0"/>
		<move segment="beard_edge_5" node="2" dx="-0.05" dy="0"/>
		<move segment="stubble_cheek_line" node="2" dx="-2.26" dy="0"/>
		<move segment="stubble_cheek_line" node="3" dx="-8.17" dy="0"/>
		<move segment="stubble_sideburn" node="0" dx="-8.17" dy="0"/>
		<move segment="stubble_sideburn" node="1" dx="-14" dy="0"/>
		<move segment="stubble_edge_1" node="0" dx="-14" dy="0"/>
		<move segment="stubble_edge_1" node="1" dx="-13.94" dy="0"/>
		<move segment="stubble_edge_1" node="2" dx="-13.75" dy="0"/>
		<move segment="stubble_edge_1" node="3" dx="-13.46" dy="0"/>
		<move segment="stubble_edge_2" node="0" dx="-13.46" dy="0"/>
		<move segment="stubble_edge_2" node="1" dx="-13.13" dy="0"/>
		<move segment="stubble_edge_2" node="2" dx="-12.7" dy="0"/>
		<move segment="stubble_edge_2" node="3" dx="-12.19" dy="0"/>
		<move segment="stubble_edge_3" node="0" dx="-12.19" dy="0"/>
		<move segment="stubble_edge_3" node="1" dx="-11.57" dy="0"/>
		<move segment="stubble_edge_3" node="2" dx="-10.84" dy="0"/>
		<move segment="stubble_edge_3" node="3" dx="-10" dy="0"/>
		<move segment="stubble_edge_4" node="0" dx="-10" dy="0"/>
		<move segment="stubble_edge_4" node="1" dx="-5.79" dy="0"/>
		<move segment="stubble_edge_4" node="2" dx="-2.96" dy="0"/>
		<move segment="stubble_edge_4" node="3" dx="-1.25" dy="0"/>
		<move segment="stubble_edge_5" node="0" dx="-1.25" dy="0"/>
		<move segment="stubble_edge_5" node="1" dx="-0.37" dy="0"/>
		<move segment="stubble_edge_5" node="2" dx="-0.05" dy="0"/>
		<move segment="goatee_chin" node="0" dx="-0.38" dy="0"/>
		<move segment="goatee_chin" node="1" dx="-0.69" dy="0"/>
		<move segment="goatee_chin" node="2" dx="-0.13" dy="0"/>
		<move segment="round_arm" node="1" dx="-6.66" dy="0"/>
		<move segment="round_arm" node="2" dx="-10.95" dy="0"/>
		<move segment="round_arm" node="3" dx="-13.96" dy="0"/>
		<move segment="rectangular_arm" node="1" dx="-5.49" dy="0"/>
		<move segment="rectangular_arm" node="2" dx="-10.47" dy="0"/>
		<move segment="rectangular_arm" node="3" dx="-13.96" dy="0"/>
		<move segment="cat_eye_arm" node="1" dx="-5.87" dy="0"/>
		<move segment="cat_eye_arm" node="2" dx="-10.63" dy="0"/>
		<move segment="cat_eye_arm" node="3" dx="-13.98" dy="0"/>
		<!-- /styles -->
	</morph>

	<!-- a broad, square jaw (+1) or a narrow, tapered one (-1): the jaw's corner and its two
	     neighbouring control points move together, so the outline stays smooth there; the
	     chin's side point only rises or falls, to keep the chin where an open mouth reaches -->
	<morph id="jaw" label="jaw" min="-1" max="1">
		<move segment="head_cheek" node="2" dx="-6.5" dy="0"/>
		<move segment="head_cheek" node="3" dx="-11.7" dy="3.9"/>
		<move segment="head_jaw" node="1" dx="-14.3" dy="0"/>
		<move segment="head_jaw" node="2" dx="0" dy="-0.95"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_cheek_line" node="2" dx="-0.59" dy="0.07"/>
		<move segment="beard_edge_1" node="1" dx="-0.37" dy="0.01"/>
		<move segment="beard_edge_1" node="2" dx="-1.31" dy="0.08"/>
		<move segment="beard_edge_1" node="3" dx="-2.62" dy="0.25"/>
		<move segment="beard_edge_2" node="0" dx="-2.62" dy="0.25"/>
		<move segment="beard_edge_2" node="1" dx="-3.9" dy="0.49"/>
		<move segment="beard_edge_2" node="2" dx="-5.34" dy="0.84"/>
		<move segment="beard_edge_2" node="3" dx="-6.88" dy="1.34"/>
		<move segment="beard_edge_3" node="0" dx="-6.88" dy="1.34"/>
		<move segment="beard_edge_3" node="1" dx="-8.49" dy="2"/>
		<move segment="beard_edge_3" node="2" dx="-10.11" dy="2.84"/>
		<move segment="beard_edge_3" node="3" dx="-11.7" dy="3.9"/>
		<move segment="beard_edge_4" node="0" dx="-11.7" dy="3.9"/>
		<move segment="beard_edge_4" node="1" dx="-11.74" dy="2.19"/>
		<move segment="beard_edge_4" node="2" dx="-9.82" dy="0.94"/>
		<move segment="beard_edge_4" node="3" dx="-6.82" dy="0.13"/>
		<move segment="beard_edge_5" node="0" dx="-6.82" dy="0.13"/>
		<move segment="beard_edge_5" node="1" dx="-3.61" dy="-0.28"/>
		<move segment="beard_edge_5" node="2" dx="-1.05" dy="0"/>
		<move segment="stubble_cheek_line" node="2" dx="-0.59" dy="0.07"/>
		<move segment="stubble_edge_1" node="1" dx="-0.37" dy="0.01"/>
		<move segment="stubble_edge_1" node="2" dx="-1.31" dy="0.08"/>
		<move segment="stubble_edge_1" node="3" dx="-2.62" dy="0.25"/>
		<move segment="stubble_edge_2" node="0" dx="-2.62" dy="0.25"/>
		<move segment="stubble_edge_2" node="1" dx="-3.9" dy="0.49"/>
		<move segment="stubble_edge_2" node="2" dx="-5.34" dy="0.84"/>
		<move segment="stubble_edge_2" node="3" dx="-6.88" dy="1.34"/>
		<move segment="stubble_edge_3" node="0" dx="-6.88" dy="1.34"/>
		<move segment="stubble_edge_3" node="1" dx="-8.49" dy="2"/>
		<move segment="stubble_edge_3" node="2" dx="-10.11" dy="2.84"/>
		<move segment="stubble_edge_3" node="3" dx="-11.7" dy="3.9"/>
		<move segment="stubble_edge_4" node="0" dx="-11.7" dy="3.9"/>
		<move segment="stubble_edge_4" node="1" dx="-11.74" dy="2.19"/>
		<move segment="stubble_edge_4" node="2" dx="-9.82" dy="0.94"/>
		<move segment="stubble_edge_4" node="3" dx="-6.82" dy="0.13"/>
		<move segment="stubble_edge_5" node="0" dx="-6.82" dy="0.13"/>
		<move segment="stubble_edge_5" node="1" dx="-3.61" dy="-0.28"/>
		<move segment="stubble_edge_5" node="2" dx="-1.05" dy="0"/>
		<move segment="goatee_chin" node="0" dx="-1.73" dy="0.08"/>
		<move segment="goatee_chin" node="1" dx="-4.98" dy="-0.12"/>
		<move segment="goatee_chin" node="2" dx="-1.94" dy="0"/>
		<move segment="round_arm" node="1" dx="-0.12" dy="0"/>
		<move segment="round_arm" node="2" dx="-0.2" dy="0"/>
		<move segment="round_arm" node="3" dx="-0.25" dy="0.01"/>
		<move segment="rectangular_arm" node="1" dx="-0.09" dy="0"/>
		<move segment="rectangular_arm" node="2" dx="-0.16" dy="0"/>
		<move segment="rectangular_arm" node="3" dx="-0.22" dy="0"/>
		<move segment="cat_eye_arm" node="1" dx="-0.04" dy="0"/>
		<move segment="cat_eye_arm" node="2" dx="-0.08" dy="0"/>
		<move segment="cat_eye_arm" node="3" dx="-0.11" dy="0"/>
		<!-- /styles -->
	</morph>

	<!-- a longer, stronger chin (+1) or a short one (-1): the chin creases move with it, the
	     jaw's corner a little, and the jaw drops as much further (or less), so an open mouth
	     keeps its place above the chin (fear at exaggeration 2 brings the lower lip's end within
	     a tenth of a unit of it). All its moves are in y, so with the jaw's width they add up
	     there almost without a cross term -->
	<morph id="chin" label="chin" min="-1" max="1">
		<move segment="head_cheek" node="2" dx="0" dy="2"/>
		<move segment="head_cheek" node="3" dx="0" dy="3.5"/>
		<move segment="head_jaw" node="1" dx="0" dy="9.5"/>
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
		<move muscle="jaw" point="1" dx="0" dy="9.72"/>
		<move muscle="jaw_speech" point="1" dx="0" dy="9.72"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_cheek_line" node="2" dx="0" dy="0.18"/>
		<move segment="beard_edge_1" node="1" dx="0" dy="0.11"/>
		<move segment="beard_edge_1" node="2" dx="0" dy="0.4"/>
		<move segment="beard_edge_1" node="3" dx="0" dy="0.8"/>
		<move segment="beard_edge_2" node="0" dx="0" dy="0.8"/>
		<move segment="beard_edge_2" node="1" dx="0" dy="1.19"/>
		<move segment="beard_edge_2" node="2" dx="0" dy="1.62"/>
		<move segment="beard_edge_2" node="3" dx="0" dy="2.08"/>
		<move segment="beard_edge_3" node="0" dx="0" dy="2.08"/>
		<move segment="beard_edge_3" node="1" dx="0" dy="2.56"/>
		<move segment="beard_edge_3" node="2" dx="0" dy="3.04"/>
		<move segment="beard_edge_3" node="3" dx="0" dy="3.5"/>
		<move segment="beard_edge_4" node="0" dx="0" dy="3.5"/>
		<move segment="beard_edge_4" node="1" dx="0" dy="6.03"/>
		<move segment="beard_edge_4" node="2" dx="0" dy="7.74"/>
		<move segment="beard_edge_4" node="3" dx="0" dy="8.81"/>
		<move segment="beard_edge_5" node="0" dx="0" dy="8.81"/>
		<move segment="beard_edge_5" node="1" dx="0" dy="9.43"/>
		<move segment="beard_edge_5" node="2" dx="0" dy="10"/>
		<move segment="beard_edge_5" node="3" dx="0" dy="10"/>
		<move segment="stubble_cheek_line" node="2" dx="0" dy="0.18"/>
		<move segment="stubble_edge_1" node="1" dx="0" dy="0.11"/>
		<move segment="stubble_edge_1" node="2" dx="0" dy="0.4"/>
		<move segment="stubble_edge_1" node="3" dx="0" dy="0.8"/>
		<move segment="stubble_edge_2" node="0" dx="0" dy="0.8"/>
		<move segment="stubble_edge_2" node="1" dx="0" dy="1.19"/>
		<move segment="stubble_edge_2" node="2" dx="0" dy="1.62"/>
		<move segment="stubble_edge_2" node="3" dx="0" dy="2.08"/>
		<move segment="stubble_edge_3" node="0" dx="0" dy="2.08"/>
		<move segment="stubble_edge_3" node="1" dx="0" dy="2.56"/>
		<move segment="stubble_edge_3" node="2" dx="0" dy="3.04"/>
		<move segment="stubble_edge_3" node="3" dx="0" dy="3.5"/>
		<move segment="stubble_edge_4" node="0" dx="0" dy="3.5"/>
		<move segment="stubble_edge_4" node="1" dx="0" dy="6.03"/>
		<move segment="stubble_edge_4" node="2" dx="0" dy="7.74"/>
		<move segment="stubble_edge_4" node="3" dx="0" dy="8.81"/>
		<move segment="stubble_edge_5" node="0" dx="0" dy="8.81"/>
		<move segment="stubble_edge_5" node="1" dx="0" dy="9.43"/>
		<move segment="stubble_edge_5" node="2" dx="0" dy="10"/>
		<move segment="stubble_edge_5" node="3" dx="0" dy="10"/>
		<move segment="goatee_chin" node="0" dx="0" dy="1.85"/>
		<move segment="goatee_chin" node="1" dx="0" dy="8.79"/>
		<move segment="goatee_chin" node="2" dx="0" dy="8.75"/>
		<move segment="goatee_chin" node="3" dx="0" dy="8.75"/>
		<move segment="round_arm" node="2" dx="0" dy="0.06"/>
		<move segment="round_arm" node="3" dx="0" dy="0.08"/>
		<move segment="rectangular_arm" node="2" dx="0" dy="0.05"/>
		<move segment="rectangular_arm" node="3" dx="0" dy="0.07"/>
		<!-- /styles -->
	</morph>

	<!-- full, round cheeks (+1) or hollow ones (-1). The cheek's control points move along the
	     outline's tangents at the temple and the jaw's corner, so neither gets a corner -->
	<morph id="cheeks" label="cheek fullness" min="-1" max="1">
		<move segment="head_cheek" node="1" dx="0" dy="15.6"/>
		<move segment="head_cheek" node="2" dx="-9.1" dy="-16.9"/>
		<move segment="wr_nasolabial" node="1" dx="-1.95" dy="0"/>
		<move segment="wr_nasolabial" node="2" dx="-2.6" dy="0"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_cheek_line" node="2" dx="-0.54" dy="0.06"/>
		<move segment="beard_cheek_line" node="3" dx="0" dy="0.22"/>
		<move segment="beard_sideburn" node="0" dx="0" dy="0.22"/>
		<move segment="beard_sideburn" node="1" dx="0" dy="0.38"/>
		<move segment="beard_edge_1" node="0" dx="0" dy="0.38"/>
		<move segment="beard_edge_1" node="1" dx="-0.47" dy="4.01"/>
		<move segment="beard_edge_1" node="2" dx="-1.5" dy="3.99"/>
		<move segment="beard_edge_1" node="3" dx="-2.62" dy="1.87"/>
		<move segment="beard_edge_2" node="0" dx="-2.62" dy="1.87"/>
		<move segment="beard_edge_2" node="1" dx="-3.41" dy="-0.49"/>
		<move segment="beard_edge_2" node="2" dx="-3.93" dy="-2.81"/>
		<move segment="beard_edge_2" node="3" dx="-4.01" dy="-4.5"/>
		<move segment="beard_edge_3" node="0" dx="-4.01" dy="-4.5"/>
		<move segment="beard_edge_3" node="1" dx="-3.49" dy="-4.99"/>
		<move segment="beard_edge_3" node="2" dx="-2.21" dy="-3.69"/>
		<move segment="stubble_cheek_line" node="2" dx="-0.54" dy="0.06"/>
		<move segment="stubble_cheek_line" node="3" dx="0" dy="0.22"/>
		<move segment="stubble_sideburn" node="0" dx="0" dy="0.22"/>
		<move segment="stubble_sideburn" node="1" dx="0" dy="0.38"/>
		<move segment="stubble_edge_1" node="0" dx="0" dy="0.38"/>
		<move segment="stubble_edge_1" node="1" dx="-0.47" dy="4.01"/>
		<move segment="stubble_edge_1" node="2" dx="-1.5" dy="3.99"/>
		<move segment="stubble_edge_1" node="3" dx="-2.62" dy="1.87"/>
		<move segment="stubble_edge_2" node="0" dx="-2.62" dy="1.87"/>
		<move segment="stubble_edge_2" node="1" dx="-3.41" dy="-0.49"/>
		<move segment="stubble_edge_2" node="2" dx="-3.93" dy="-2.81"/>
		<move segment="stubble_edge_2" node="3" dx="-4.01" dy="-4.5"/>
		<move segment="stubble_edge_3" node="0" dx="-4.01" dy="-4.5"/>
		<move segment="stubble_edge_3" node="1" dx="-3.49" dy="-4.99"/>
		<move segment="stubble_edge_3" node="2" dx="-2.21" dy="-3.69"/>
		<move segment="round_arm" node="1" dx="-0.16" dy="1.74"/>
		<move segment="round_arm" node="2" dx="-0.26" dy="2.86"/>
		<move segment="round_arm" node="3" dx="-0.33" dy="3.65"/>
		<move segment="rectangular_arm" node="1" dx="-0.11" dy="1.38"/>
		<move segment="rectangular_arm" node="2" dx="-0.21" dy="2.63"/>
		<move segment="rectangular_arm" node="3" dx="-0.29" dy="3.5"/>
		<move segment="cat_eye_arm" node="1" dx="-0.06" dy="1.15"/>
		<move segment="cat_eye_arm" node="2" dx="-0.11" dy="2.08"/>
		<move segment="cat_eye_arm" node="3" dx="-0.14" dy="2.74"/>
		<!-- /styles -->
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
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="hair_long_back_top" node="0" dx="0" dy="-14"/>
		<move segment="hair_long_back_top" node="1" dx="0" dy="-14"/>
		<move segment="hair_long_back_top" node="2" dx="0" dy="-14"/>
		<move segment="hair_long_back_top" node="3" dx="0" dy="-14"/>
		<move segment="hair_long_back_side" node="0" dx="0" dy="-14"/>
		<move segment="hair_long_back_side" node="1" dx="0" dy="-14"/>
		<move segment="hair_long_back_side" node="2" dx="0" dy="-14"/>
		<move segment="hair_long_back_side" node="3" dx="0" dy="-14"/>
		<move segment="hair_long_back_ends" node="0" dx="0" dy="-14"/>
		<move segment="hair_long_back_ends" node="1" dx="0" dy="-14"/>
		<move segment="hair_long_back_ends" node="2" dx="0" dy="-14"/>
		<move segment="hair_long_back_ends" node="3" dx="0" dy="-14"/>
		<move overlay="hair_long" dx="0" dy="-14" dwidth="0" dheight="0"/>
		<move overlay="hair_curly" dx="0" dy="-2.22" dwidth="0" dheight="0"/>
		<move segment="hair_bun_top" node="0" dx="0" dy="-14"/>
		<move segment="hair_bun_top" node="1" dx="0" dy="-14"/>
		<move segment="hair_bun_top" node="2" dx="0" dy="-14"/>
		<move segment="hair_bun_top" node="3" dx="0" dy="-14"/>
		<move segment="hair_bun_bottom" node="0" dx="0" dy="-14"/>
		<move segment="hair_bun_bottom" node="1" dx="0" dy="-14"/>
		<move segment="hair_bun_bottom" node="2" dx="0" dy="-14"/>
		<move segment="hair_bun_bottom" node="3" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_1" node="0" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_1" node="1" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_1" node="2" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_1" node="3" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_2" node="0" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_2" node="1" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_2" node="2" dx="0" dy="-14"/>
		<move segment="hair_bun_strand_2" node="3" dx="0" dy="-14"/>
		<move overlay="hair_bun" dx="0" dy="-14" dwidth="0" dheight="0"/>
		<move overlay="hair_buzz" dx="0" dy="-9.43" dwidth="0" dheight="0"/>
		<move overlay="hair_bob" dx="0" dy="-4.88" dwidth="0" dheight="0"/>
		<move overlay="hair_afro" dx="0" dy="-6.51" dwidth="0" dheight="0"/>
		<move segment="hair_ponytail_over" node="0" dx="0" dy="-14"/>
		<move segment="hair_ponytail_over" node="1" dx="0" dy="-14"/>
		<move segment="hair_ponytail_over" node="2" dx="0" dy="-14"/>
		<move segment="hair_ponytail_over" node="3" dx="0" dy="-14"/>
		<move segment="hair_ponytail_fall" node="0" dx="0" dy="-14"/>
		<move segment="hair_ponytail_fall" node="1" dx="0" dy="-14"/>
		<move segment="hair_ponytail_fall" node="2" dx="0" dy="-14"/>
		<move segment="hair_ponytail_fall" node="3" dx="0" dy="-14"/>
		<move segment="hair_ponytail_tip" node="0" dx="0" dy="-14"/>
		<move segment="hair_ponytail_tip" node="1" dx="0" dy="-14"/>
		<move segment="hair_ponytail_tip" node="2" dx="0" dy="-14"/>
		<move segment="hair_ponytail_tip" node="3" dx="0" dy="-14"/>
		<move segment="hair_ponytail_back" node="0" dx="0" dy="-14"/>
		<move segment="hair_ponytail_back" node="1" dx="0" dy="-14"/>
		<move segment="hair_ponytail_back" node="2" dx="0" dy="-14"/>
		<move segment="hair_ponytail_back" node="3" dx="0" dy="-14"/>
		<move segment="hair_ponytail_root" node="0" dx="0" dy="-14"/>
		<move segment="hair_ponytail_root" node="1" dx="0" dy="-14"/>
		<move segment="hair_ponytail_root" node="2" dx="0" dy="-14"/>
		<move segment="hair_ponytail_root" node="3" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_1" node="0" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_1" node="1" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_1" node="2" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_1" node="3" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_2" node="0" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_2" node="1" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_2" node="2" dx="0" dy="-14"/>
		<move segment="hair_ponytail_strand_2" node="3" dx="0" dy="-14"/>
		<move overlay="hair_ponytail" dx="0" dy="-14" dwidth="0" dheight="0"/>
		<move overlay="hair_receding" dx="0" dy="-14" dwidth="0" dheight="0"/>
		<!-- /styles -->
	</morph>

	<!-- ============================================================== eyes -->

	<!-- bigger (+1) or smaller (-1) eyes: each eye scaled by 15 % about its centre (-64, 0),
	     with the lid muscles' travel (so a blink still closes exactly), the gaze's reach and the
	     wrinkles around it; the iris grows less than the eye (irises vary little) -->
	<morph id="eye_size" label="eye size" min="-1" max="1">
		<move segment="lid_upper" node="0" dx="-5.1" dy="0.3"/>
		<move segment="lid_upper" node="1" dx="-3.6" dy="-3.3"/>
		<move segment="lid_upper" node="2" dx="2.7" dy="-3.6"/>
		<move segment="lid_upper" node="3" dx="5.1" dy="0.75"/>
		<move segment="lid_lower" node="1" dx="3" dy="3"/>
		<move segment="lid_lower" node="2" dx="-3" dy="3"/>
		<move muscle="levator_palpebrae" point="0" dx="0" dy="3.6"/>
		<move muscle="levator_palpebrae" point="1" dx="0" dy="-3"/>
		<move muscle="levator_palpebrae" point="2" dx="0" dy="-4.4"/>
		<move muscle="levator_palpebrae" point="3" dx="0" dy="-5.4"/>
		<move muscle="orbicularis_oculi_palpebralis" point="0" dx="0" dy="-3.3"/>
		<move muscle="orbicularis_oculi_palpebralis" point="1" dx="0" dy="3"/>
		<move muscle="orbicularis_oculi" point="0" dx="0" dy="3.3"/>
		<move muscle="orbicularis_oculi" point="1" dx="0" dy="-0.3"/>
		<move muscle="rectus_medialis" point="1" dx="1.65" dy="0"/>
		<move muscle="rectus_lateralis" point="1" dx="-1.65" dy="0"/>
		<move muscle="rectus_superior" point="1" dx="0" dy="-1.2"/>
		<move muscle="rectus_inferior" point="1" dx="0" dy="0.83"/>
		<move fill="iris" dx="0" dy="0" grow="0.06"/>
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
		<move segment="wr_lowerlid" node="0" dx="3" dy="3.75"/>
		<move segment="wr_lowerlid" node="1" dx="1.38" dy="3.75"/>
		<move segment="wr_lowerlid" node="2" dx="-1.62" dy="3.75"/>
		<move segment="wr_lowerlid" node="3" dx="-3.62" dy="3.75"/>
		<move muscle="lowerlid_lines" dx="0" dy="3.75"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="round_rim_1" node="0" dx="5.25" dy="0.52"/>
		<move segment="round_rim_1" node="1" dx="5.25" dy="-2.29"/>
		<move segment="round_rim_1" node="2" dx="2.9" dy="-4.57"/>
		<move segment="round_rim_1" node="3" dx="0" dy="-4.57"/>
		<move segment="round_rim_2" node="0" dx="0" dy="-4.57"/>
		<move segment="round_rim_2" node="1" dx="-2.9" dy="-4.57"/>
		<move segment="round_rim_2" node="2" dx="-5.25" dy="-2.29"/>
		<move segment="round_rim_2" node="3" dx="-5.25" dy="0.52"/>
		<move segment="round_rim_3" node="0" dx="-5.25" dy="0.52"/>
		<move segment="round_rim_3" node="1" dx="-5.25" dy="3.34"/>
		<move segment="round_rim_3" node="2" dx="-2.9" dy="5.62"/>
		<move segment="round_rim_3" node="3" dx="0" dy="5.62"/>
		<move segment="round_rim_4" node="0" dx="0" dy="5.62"/>
		<move segment="round_rim_4" node="1" dx="2.9" dy="5.62"/>
		<move segment="round_rim_4" node="2" dx="5.25" dy="3.34"/>
		<move segment="round_rim_4" node="3" dx="5.25" dy="0.52"/>
		<move segment="round_bridge" node="0" dx="5.25" dy="-0.37"/>
		<move segment="round_bridge" node="1" dx="4.55" dy="-1.29"/>
		<move segment="round_bridge" node="2" dx="2.32" dy="-0.52"/>
		<move segment="round_arm" node="0" dx="-5.25" dy="-0.37"/>
		<move segment="round_arm" node="1" dx="-5.18" dy="-0.51"/>
		<move segment="round_arm" node="2" dx="-2.78" dy="-0.21"/>
		<move segment="rectangular_rim_1" node="0" dx="6" dy="-2.17"/>
		<move segment="rectangular_rim_1" node="1" dx="6" dy="-3"/>
		<move segment="rectangular_rim_1" node="2" dx="5.33" dy="-3.67"/>
		<move segment="rectangular_rim_1" node="3" dx="4.5" dy="-3.67"/>
		<move segment="rectangular_rim_2" node="0" dx="4.5" dy="-3.67"/>
		<move segment="rectangular_rim_2" node="1" dx="3" dy="-3.67"/>
		<move segment="rectangular_rim_2" node="2" dx="-3.6" dy="-3.67"/>
		<move segment="rectangular_rim_2" node="3" dx="-5.1" dy="-3.67"/>
		<move segment="rectangular_rim_3" node="0" dx="-5.1" dy="-3.67"/>
		<move segment="rectangular_rim_3" node="1" dx="-5.93" dy="-3.67"/>
		<move segment="rectangular_rim_3" node="2" dx="-6.6" dy="-3"/>
		<move segment="rectangular_rim_3" node="3" dx="-6.6" dy="-2.17"/>
		<move segment="rectangular_rim_4" node="0" dx="-6.6" dy="-2.17"/>
		<move segment="rectangular_rim_4" node="1" dx="-6.6" dy="-0.97"/>
		<move segment="rectangular_rim_4" node="2" dx="-6" dy="3.75"/>
		<move segment="rectangular_rim_4" node="3" dx="-5.1" dy="4.42"/>
		<move segment="rectangular_rim_5" node="0" dx="-5.1" dy="4.42"/>
		<move segment="rectangular_rim_5" node="1" dx="-3.6" dy="4.42"/>
		<move segment="rectangular_rim_5" node="2" dx="3" dy="4.42"/>
		<move segment="rectangular_rim_5" node="3" dx="4.5" dy="4.42"/>
		<move segment="rectangular_rim_6" node="0" dx="4.5" dy="4.42"/>
		<move segment="rectangular_rim_6" node="1" dx="5.33" dy="4.42"/>
		<move segment="rectangular_rim_6" node="2" dx="6" dy="3.75"/>
		<move segment="rectangular_rim_6" node="3" dx="6" dy="2.92"/>
		<move segment="rectangular_rim_7" node="0" dx="6" dy="2.92"/>
		<move segment="rectangular_rim_7" node="1" dx="6" dy="1.72"/>
		<move segment="rectangular_rim_7" node="2" dx="6" dy="-0.97"/>
		<move segment="rectangular_rim_7" node="3" dx="6" dy="-2.17"/>
		<move segment="rectangular_bridge" node="0" dx="6" dy="-0.67"/>
		<move segment="rectangular_bridge" node="1" dx="4.99" dy="-1.12"/>
		<move segment="rectangular_bridge" node="2" dx="2.8" dy="-0.52"/>
		<move segment="rectangular_arm" node="0" dx="-6.6" dy="-1.57"/>
		<move segment="rectangular_arm" node="1" dx="-6.01" dy="-0.96"/>
		<move segment="rectangular_arm" node="2" dx="-3.22" dy="-0.36"/>
		<move segment="cat_eye_rim_1" node="0" dx="5.7" dy="-0.37"/>
		<move segment="cat_eye_rim_1" node="1" dx="6" dy="-2.77"/>
		<move segment="cat_eye_rim_1" node="2" dx="3.6" dy="-3.67"/>
		<move segment="cat_eye_rim_1" node="3" dx="0.3" dy="-3.67"/>
		<move segment="cat_eye_rim_2" node="0" dx="0.3" dy="-3.67"/>
		<move segment="cat_eye_rim_2" node="1" dx="-3" dy="-3.67"/>
		<move segment="cat_eye_rim_2" node="2" dx="-6" dy="-4.27"/>
		<move segment="cat_eye_rim_2" node="3" dx="-7.8" dy="-4.87"/>
		<move segment="cat_eye_rim_3" node="0" dx="-7.8" dy="-4.87"/>
		<move segment="cat_eye_rim_3" node="1" dx="-7.5" dy="-2.47"/>
		<move segment="cat_eye_rim_3" node="2" dx="-6" dy="1.42"/>
		<move segment="cat_eye_rim_3" node="3" dx="-3.6" dy="3.52"/>
		<move segment="cat_eye_rim_4" node="0" dx="-3.6" dy="3.52"/>
		<move segment="cat_eye_rim_4" node="1" dx="-1.2" dy="5.62"/>
		<move segment="cat_eye_rim_4" node="2" dx="3.3" dy="5.32"/>
		<move segment="cat_eye_rim_4" node="3" dx="4.8" dy="3.52"/>
		<move segment="cat_eye_rim_5" node="0" dx="4.8" dy="3.52"/>
		<move segment="cat_eye_rim_5" node="1" dx="5.7" dy="2.32"/>
		<move segment="cat_eye_rim_5" node="2" dx="5.55" dy="1.12"/>
		<move segment="cat_eye_rim_5" node="3" dx="5.7" dy="-0.37"/>
		<move segment="cat_eye_bridge" node="0" dx="5.7" dy="-0.67"/>
		<move segment="cat_eye_bridge" node="1" dx="4.78" dy="-1.3"/>
		<move segment="cat_eye_bridge" node="2" dx="2.58" dy="-0.58"/>
		<move segment="cat_eye_arm" node="0" dx="-7.5" dy="-3.97"/>
		<move segment="cat_eye_arm" node="1" dx="-6.18" dy="-1.96"/>
		<move segment="cat_eye_arm" node="2" dx="-3.17" dy="-0.67"/>
		<!-- /styles -->
	</morph>

	<!-- wide-set (+1) or close-set (-1) eyes: each eye moves out or in whole, with its muscles,
	     its iris and its wrinkles; the brows follow most of the way. The eyeball's rectangle in
	     the iris fill spans both eyes about the midline, so it grows a little (3 %) to still
	     reach a wide-set eye's outer corner when the eyes look sideways -->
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
		<move fill="iris" dx="-5" dy="0" grow="0.03"/>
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
		<move segment="brow_line" node="0" dx="-3.5" dy="0"/>
		<move segment="brow_line" node="1" dx="-3.5" dy="0"/>
		<move segment="brow_line" node="2" dx="-3.5" dy="0"/>
		<move segment="brow_line" node="3" dx="-3.5" dy="0"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="round_rim_1" node="0" dx="-5" dy="0"/>
		<move segment="round_rim_1" node="1" dx="-5" dy="0"/>
		<move segment="round_rim_1" node="2" dx="-5" dy="0"/>
		<move segment="round_rim_1" node="3" dx="-5" dy="0"/>
		<move segment="round_rim_2" node="0" dx="-5" dy="0"/>
		<move segment="round_rim_2" node="1" dx="-5" dy="0"/>
		<move segment="round_rim_2" node="2" dx="-5" dy="0"/>
		<move segment="round_rim_2" node="3" dx="-5" dy="0"/>
		<move segment="round_rim_3" node="0" dx="-5" dy="0"/>
		<move segment="round_rim_3" node="1" dx="-5" dy="0"/>
		<move segment="round_rim_3" node="2" dx="-5" dy="0"/>
		<move segment="round_rim_3" node="3" dx="-5" dy="0"/>
		<move segment="round_rim_4" node="0" dx="-5" dy="0"/>
		<move segment="round_rim_4" node="1" dx="-5" dy="0"/>
		<move segment="round_rim_4" node="2" dx="-5" dy="0"/>
		<move segment="round_rim_4" node="3" dx="-5" dy="0"/>
		<move segment="round_bridge" node="0" dx="-5" dy="0"/>
		<move segment="round_bridge" node="1" dx="-3.45" dy="0"/>
		<move segment="round_bridge" node="2" dx="-1.38" dy="0"/>
		<move segment="round_arm" node="0" dx="-5" dy="0"/>
		<move segment="round_arm" node="1" dx="-2.62" dy="0"/>
		<move segment="round_arm" node="2" dx="-1.08" dy="0"/>
		<move segment="rectangular_rim_1" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_rim_1" node="1" dx="-5" dy="0"/>
		<move segment="rectangular_rim_1" node="2" dx="-5" dy="0"/>
		<move segment="rectangular_rim_1" node="3" dx="-5" dy="0"/>
		<move segment="rectangular_rim_2" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_rim_2" node="1" dx="-5" dy="0"/>
		<move segment="rectangular_rim_2" node="2" dx="-5" dy="0"/>
		<move segment="rectangular_rim_2" node="3" dx="-5" dy="0"/>
		<move segment="rectangular_rim_3" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_rim_3" node="1" dx="-5" dy="0"/>
		<move segment="rectangular_rim_3" node="2" dx="-5" dy="0"/>
		<move segment="rectangular_rim_3" node="3" dx="-5" dy="0"/>
		<move segment="rectangular_rim_4" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_rim_4" node="1" dx="-5" dy="0"/>
		<move segment="rectangular_rim_4" node="2" dx="-5" dy="0"/>
		<move segment="rectangular_rim_4" node="3" dx="-5" dy="0"/>
		<move segment="rectangular_rim_5" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_rim_5" node="1" dx="-5" dy="0"/>
		<move segment="rectangular_rim_5" node="2" dx="-5" dy="0"/>
		<move segment="rectangular_rim_5" node="3" dx="-5" dy="0"/>
		<move segment="rectangular_rim_6" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_rim_6" node="1" dx="-5" dy="0"/>
		<move segment="rectangular_rim_6" node="2" dx="-5" dy="0"/>
		<move segment="rectangular_rim_6" node="3" dx="-5" dy="0"/>
		<move segment="rectangular_rim_7" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_rim_7" node="1" dx="-5" dy="0"/>
		<move segment="rectangular_rim_7" node="2" dx="-5" dy="0"/>
		<move segment="rectangular_rim_7" node="3" dx="-5" dy="0"/>
		<move segment="rectangular_bridge" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_bridge" node="1" dx="-3.54" dy="0"/>
		<move segment="rectangular_bridge" node="2" dx="-1.67" dy="0"/>
		<move segment="rectangular_arm" node="0" dx="-5" dy="0"/>
		<move segment="rectangular_arm" node="1" dx="-3.04" dy="0"/>
		<move segment="rectangular_arm" node="2" dx="-1.25" dy="0"/>
		<move segment="cat_eye_rim_1" node="0" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_1" node="1" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_1" node="2" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_1" node="3" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_2" node="0" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_2" node="1" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_2" node="2" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_2" node="3" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_3" node="0" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_3" node="1" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_3" node="2" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_3" node="3" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_4" node="0" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_4" node="1" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_4" node="2" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_4" node="3" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_5" node="0" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_5" node="1" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_5" node="2" dx="-5" dy="0"/>
		<move segment="cat_eye_rim_5" node="3" dx="-5" dy="0"/>
		<move segment="cat_eye_bridge" node="0" dx="-5" dy="0"/>
		<move segment="cat_eye_bridge" node="1" dx="-3.46" dy="0"/>
		<move segment="cat_eye_bridge" node="2" dx="-1.54" dy="0"/>
		<move segment="cat_eye_arm" node="0" dx="-5" dy="0"/>
		<move segment="cat_eye_arm" node="1" dx="-2.9" dy="0"/>
		<move segment="cat_eye_arm" node="2" dx="-1.2" dy="0"/>
		<!-- /styles -->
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
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="round_rim_1" node="0" dx="0" dy="-1.1"/>
		<move segment="round_rim_1" node="1" dx="0" dy="-1.1"/>
		<move segment="round_rim_1" node="2" dx="0" dy="-1.1"/>
		<move segment="round_rim_1" node="3" dx="0" dy="-1.1"/>
		<move segment="round_rim_2" node="0" dx="0" dy="-1.1"/>
		<move segment="round_rim_2" node="1" dx="0" dy="-1.1"/>
		<move segment="round_rim_2" node="2" dx="0" dy="-1.1"/>
		<move segment="round_rim_2" node="3" dx="0" dy="-1.1"/>
		<move segment="round_rim_3" node="0" dx="0" dy="-1.1"/>
		<move segment="round_rim_3" node="1" dx="0" dy="-1.1"/>
		<move segment="round_rim_3" node="2" dx="0" dy="-1.1"/>
		<move segment="round_rim_3" node="3" dx="0" dy="-1.1"/>
		<move segment="round_rim_4" node="0" dx="0" dy="-1.1"/>
		<move segment="round_rim_4" node="1" dx="0" dy="-1.1"/>
		<move segment="round_rim_4" node="2" dx="0" dy="-1.1"/>
		<move segment="round_rim_4" node="3" dx="0" dy="-1.1"/>
		<move segment="round_bridge" node="0" dx="0" dy="-1.1"/>
		<move segment="round_bridge" node="1" dx="0" dy="-0.76"/>
		<move segment="round_bridge" node="2" dx="0" dy="-0.3"/>
		<move segment="round_arm" node="0" dx="0" dy="-1.1"/>
		<move segment="round_arm" node="1" dx="0" dy="-0.58"/>
		<move segment="round_arm" node="2" dx="0" dy="-0.24"/>
		<move segment="rectangular_rim_1" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_1" node="1" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_1" node="2" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_1" node="3" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_2" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_2" node="1" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_2" node="2" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_2" node="3" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_3" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_3" node="1" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_3" node="2" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_3" node="3" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_4" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_4" node="1" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_4" node="2" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_4" node="3" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_5" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_5" node="1" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_5" node="2" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_5" node="3" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_6" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_6" node="1" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_6" node="2" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_6" node="3" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_7" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_7" node="1" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_7" node="2" dx="0" dy="-1.1"/>
		<move segment="rectangular_rim_7" node="3" dx="0" dy="-1.1"/>
		<move segment="rectangular_bridge" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_bridge" node="1" dx="0" dy="-0.78"/>
		<move segment="rectangular_bridge" node="2" dx="0" dy="-0.37"/>
		<move segment="rectangular_arm" node="0" dx="0" dy="-1.1"/>
		<move segment="rectangular_arm" node="1" dx="0" dy="-0.67"/>
		<move segment="rectangular_arm" node="2" dx="0" dy="-0.28"/>
		<move segment="cat_eye_rim_1" node="0" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_1" node="1" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_1" node="2" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_1" node="3" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_2" node="0" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_2" node="1" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_2" node="2" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_2" node="3" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_3" node="0" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_3" node="1" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_3" node="2" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_3" node="3" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_4" node="0" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_4" node="1" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_4" node="2" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_4" node="3" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_5" node="0" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_5" node="1" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_5" node="2" dx="0" dy="-1.1"/>
		<move segment="cat_eye_rim_5" node="3" dx="0" dy="-1.1"/>
		<move segment="cat_eye_bridge" node="0" dx="0" dy="-1.1"/>
		<move segment="cat_eye_bridge" node="1" dx="0" dy="-0.76"/>
		<move segment="cat_eye_bridge" node="2" dx="0" dy="-0.34"/>
		<move segment="cat_eye_arm" node="0" dx="0" dy="-1.1"/>
		<move segment="cat_eye_arm" node="1" dx="0" dy="-0.64"/>
		<move segment="cat_eye_arm" node="2" dx="0" dy="-0.26"/>
		<!-- /styles -->
	</morph>

	<!-- a heavier upper lid fold (+1: the lid lies lower and flatter over the iris, hooded) or a
	     lighter one (-1: a rounder, more open lid). The face draws no crease line of its own, so
	     the fold is the upper lid's curve; the closing muscle's travel changes with it -->
	<morph id="lid_fold" label="lid fold" min="-1" max="1">
		<move segment="lid_upper" node="1" dx="0" dy="3.8"/>
		<move segment="lid_upper" node="2" dx="0" dy="4.5"/>
		<move muscle="orbicularis_oculi_palpebralis" point="1" dx="0" dy="-4.56"/>
		<move muscle="levator_palpebrae" point="0" dx="0" dy="-5.1"/>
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
	     brows stretches or shortens at its top. Low brows have less room above the eye: the
	     brow lowerer (procerus) pulls them a quarter less far down, high ones a quarter further -->
	<morph id="brow_height" label="brow height" min="-1" max="1">
		<move segment="brow_line" node="0" dx="0" dy="-6"/>
		<move segment="brow_line" node="1" dx="0" dy="-6"/>
		<move segment="brow_line" node="2" dx="0" dy="-6"/>
		<move segment="brow_line" node="3" dx="0" dy="-6"/>
		<move muscle="frontalis_medial" dx="0" dy="-6"/>
		<move muscle="frontalis_lateral" dx="0" dy="-6"/>
		<move muscle="procerus" dx="0" dy="-6"/>
		<move muscle="procerus" point="1" dx="0" dy="3.5"/>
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
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_undernose" node="0" dx="0" dy="7"/>
		<move segment="beard_undernose" node="1" dx="0" dy="7"/>
		<move segment="beard_undernose" node="2" dx="0" dy="7"/>
		<move segment="beard_undernose" node="3" dx="0" dy="7"/>
		<move segment="stubble_undernose" node="0" dx="0" dy="7"/>
		<move segment="stubble_undernose" node="1" dx="0" dy="7"/>
		<move segment="stubble_undernose" node="2" dx="0" dy="7"/>
		<move segment="stubble_undernose" node="3" dx="0" dy="7"/>
		<move segment="goatee_undernose" node="0" dx="0" dy="7"/>
		<move segment="goatee_undernose" node="1" dx="0" dy="7"/>
		<move segment="goatee_undernose" node="2" dx="0" dy="7"/>
		<move segment="goatee_undernose" node="3" dx="0" dy="7"/>
		<move segment="moustache_top" node="0" dx="0" dy="7"/>
		<move segment="moustache_top" node="1" dx="0" dy="7"/>
		<move segment="moustache_top" node="2" dx="0" dy="7"/>
		<!-- /styles -->
	</morph>

	<!-- a wider (+1) or narrower (-1) nose: the wings and the underside's sides -->
	<morph id="nose_width" label="nose width" min="-1" max="1">
		<move segment="nose_tip" node="1" dx="-1.2" dy="0"/>
		<move segment="nose_tip" node="2" dx="-3.6" dy="0"/>
		<move segment="nose_tip" node="3" dx="-5.4" dy="0"/>
		<move segment="nose_wing" node="1" dx="-6.6" dy="0"/>
		<move segment="nose_wing" node="2" dx="-6.6" dy="0"/>
		<move segment="nose_wing" node="3" dx="-4.2" dy="0"/>
		<move segment="nose_side" node="1" dx="-1.2" dy="0"/>
		<move segment="nose_side" node="2" dx="-3" dy="0"/>
		<move segment="wr_nasolabial" node="0" dx="-3.6" dy="0"/>
		<move segment="wr_nose_1" node="2" dx="-1.8" dy="0"/>
		<move segment="wr_nose_2" node="2" dx="-1.8" dy="0"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_undernose" node="1" dx="-1.8" dy="0"/>
		<move segment="beard_undernose" node="2" dx="-2.7" dy="0"/>
		<move segment="beard_undernose" node="3" dx="-2.7" dy="0"/>
		<move segment="stubble_undernose" node="1" dx="-1.8" dy="0"/>
		<move segment="stubble_undernose" node="2" dx="-2.7" dy="0"/>
		<move segment="stubble_undernose" node="3" dx="-2.7" dy="0"/>
		<move segment="goatee_undernose" node="1" dx="-1.8" dy="0"/>
		<move segment="goatee_undernose" node="2" dx="-2.7" dy="0"/>
		<move segment="goatee_undernose" node="3" dx="-2.7" dy="0"/>
		<move segment="moustache_top" node="1" dx="-1.8" dy="0"/>
		<move segment="moustache_top" node="2" dx="-2.7" dy="0"/>
		<!-- /styles -->
	</morph>

	<!-- a round, fuller tip that hangs a little lower (+1) or a fine, lifted one (-1) -->
	<morph id="nose_tip" label="nose tip" min="-1" max="1">
		<move segment="nose_tip" node="0" dx="0" dy="4"/>
		<move segment="nose_tip" node="1" dx="0" dy="4"/>
		<move segment="nose_tip" node="2" dx="-1.5" dy="2.5"/>
		<move segment="nose_wing" node="3" dx="0" dy="-1"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_undernose" node="0" dx="0" dy="4"/>
		<move segment="beard_undernose" node="1" dx="-0.75" dy="4"/>
		<move segment="stubble_undernose" node="0" dx="0" dy="4"/>
		<move segment="stubble_undernose" node="1" dx="-0.75" dy="4"/>
		<move segment="goatee_undernose" node="0" dx="0" dy="4"/>
		<move segment="goatee_undernose" node="1" dx="-0.75" dy="4"/>
		<move segment="moustache_top" node="0" dx="0" dy="4"/>
		<move segment="moustache_top" node="1" dx="-0.75" dy="4"/>
		<!-- /styles -->
	</morph>

	<!-- ============================================================== mouth -->

	<!-- a wider (+1) or narrower (-1) mouth: the corners with the lips, the teeth, the creases
	     beside the corners and the muscles that pull the corners -->
	<morph id="mouth_width" label="mouth width" min="-1" max="1">
		<!-- at 1, wide but short of the width where smirk with a pressed mouth (PP) at exaggeration 2 folds the lower lip -->
		<move segment="lip_upper" node="1" dx="-1.6" dy="0"/>
		<move segment="lip_upper" node="2" dx="-4" dy="0"/>
		<move segment="lip_upper" node="3" dx="-4.8" dy="0"/>
		<move segment="lip_lower" node="1" dx="-4" dy="0"/>
		<move segment="lip_lower" node="2" dx="-1.6" dy="0"/>
		<move segment="lip_lower_edge" node="1" dx="-0.8" dy="0"/>
		<move segment="lip_lower_edge" node="2" dx="-1.2" dy="0"/>
		<move fill="teeth_upper" dx="-4.8" dy="0" grow="0"/>
		<move fill="teeth_lower" dx="-4.8" dy="0" grow="0"/>
		<move segment="wr_corner_dimple" node="0" dx="-4.8" dy="0"/>
		<move segment="wr_corner_dimple" node="1" dx="-4.8" dy="0"/>
		<move segment="wr_corner_dimple" node="2" dx="-4.8" dy="0"/>
		<move muscle="corner_dimples" dx="-4.8" dy="0"/>
		<move segment="wr_nasolabial" node="2" dx="-1.6" dy="0"/>
		<move segment="wr_nasolabial" node="3" dx="-3.2" dy="0"/>
		<move muscle="zygomaticus_major" dx="-4.8" dy="0"/>
		<move muscle="risorius" dx="-4.8" dy="0"/>
		<move muscle="depressor_anguli_oris" dx="-4.8" dy="0"/>
		<move muscle="orbicularis_oris" point="0" dx="-4.8" dy="0"/>
		<move muscle="orbicularis_oris" point="1" dx="-3.2" dy="0"/>
		<move muscle="buccinator" dx="-4.8" dy="0"/>
		<move muscle="platysma" point="0" dx="-4" dy="0"/>
		<move muscle="platysma" point="1" dx="-4.8" dy="0"/>
		<move muscle="incisivus_labii" point="0" dx="-4.8" dy="0"/>
		<move muscle="incisivus_labii" point="1" dx="-2.4" dy="0"/>
		<move muscle="levator_labii" dx="-1.6" dy="0"/>
		<move muscle="depressor_labii" dx="-1.6" dy="0"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_underlip" node="1" dx="-0.8" dy="0"/>
		<move segment="beard_underlip" node="2" dx="-1.2" dy="0"/>
		<move segment="beard_corner" node="2" dx="-4.8" dy="0"/>
		<move segment="beard_corner" node="3" dx="-4.8" dy="0"/>
		<move segment="beard_overlip" node="0" dx="-4.8" dy="0"/>
		<move segment="beard_overlip" node="1" dx="-4.8" dy="0"/>
		<move segment="beard_overlip" node="2" dx="-1.6" dy="0"/>
		<move segment="stubble_underlip" node="1" dx="-0.8" dy="0"/>
		<move segment="stubble_underlip" node="2" dx="-1.2" dy="0"/>
		<move segment="stubble_corner" node="2" dx="-4.8" dy="0"/>
		<move segment="stubble_corner" node="3" dx="-4.8" dy="0"/>
		<move segment="stubble_overlip" node="0" dx="-4.8" dy="0"/>
		<move segment="stubble_overlip" node="1" dx="-4.8" dy="0"/>
		<move segment="stubble_overlip" node="2" dx="-1.6" dy="0"/>
		<move segment="goatee_side" node="1" dx="-4.8" dy="0"/>
		<move segment="goatee_side" node="2" dx="-4.8" dy="0"/>
		<move segment="goatee_side" node="3" dx="-4.8" dy="0"/>
		<move segment="goatee_underlip" node="1" dx="-0.8" dy="0"/>
		<move segment="goatee_underlip" node="2" dx="-1.2" dy="0"/>
		<move segment="goatee_corner" node="2" dx="-4.8" dy="0"/>
		<move segment="goatee_corner" node="3" dx="-4.8" dy="0"/>
		<move segment="goatee_overlip" node="0" dx="-4.8" dy="0"/>
		<move segment="goatee_overlip" node="1" dx="-4.8" dy="0"/>
		<move segment="goatee_overlip" node="2" dx="-1.6" dy="0"/>
		<move segment="moustache_top" node="3" dx="-4.8" dy="0"/>
		<move segment="moustache_overlip" node="0" dx="-4.8" dy="0"/>
		<move segment="moustache_overlip" node="1" dx="-4.8" dy="0"/>
		<move segment="moustache_overlip" node="2" dx="-1.6" dy="0"/>
		<!-- /styles -->
	</morph>

	<!-- fuller (+1) or thinner (-1) lips: the lower lip's outer edge lies lower in the middle
	     (its end beside the corner stays, where an open mouth comes nearest the chin), and the
	     lip tightener that rolls it in moves with it -->
	<morph id="lip_fullness" label="lip fullness" min="-1" max="1">
		<move segment="lip_lower_edge" node="0" dx="0" dy="2.6"/>
		<move segment="lip_lower_edge" node="1" dx="-0.5" dy="2.6"/>
		<move segment="lip_lower_edge" node="2" dx="-1" dy="2.2"/>
		<move muscle="orbicularis_oris_marginalis" dx="0" dy="2.6"/>
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_underlip" node="0" dx="0" dy="2.6"/>
		<move segment="beard_underlip" node="1" dx="-0.5" dy="2.6"/>
		<move segment="beard_underlip" node="2" dx="-1" dy="2.2"/>
		<move segment="stubble_underlip" node="0" dx="0" dy="2.6"/>
		<move segment="stubble_underlip" node="1" dx="-0.5" dy="2.6"/>
		<move segment="stubble_underlip" node="2" dx="-1" dy="2.2"/>
		<move segment="goatee_underlip" node="0" dx="0" dy="2.6"/>
		<move segment="goatee_underlip" node="1" dx="-0.5" dy="2.6"/>
		<move segment="goatee_underlip" node="2" dx="-1" dy="2.2"/>
		<!-- /styles -->
	</morph>

	<!-- ============================================================== ears -->

	<!-- bigger, more outstanding ears (+1) or small, close ones (-1) -->
	<morph id="ears" label="ears" min="-1" max="1">
		<move segment="ear_rim" node="0" dx="0" dy="-5.6"/>
		<move segment="ear_rim" node="1" dx="-8.4" dy="-7"/>
		<move segment="ear_rim" node="2" dx="-9.8" dy="5.6"/>
		<move segment="ear_rim" node="3" dx="0" dy="7"/>
		<move segment="ear_fold" node="0" dx="0" dy="-4.2"/>
		<move segment="ear_fold" node="1" dx="-5.6" dy="-5.6"/>
		<move segment="ear_fold" node="2" dx="-5.6" dy="4.2"/>
		<move segment="ear_fold" node="3" dx="0" dy="5.6"/>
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
		<move muscle="levator_palpebrae" point="0" dx="0" dy="-3.4"/>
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
		<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->
		<move segment="beard_undernose" node="0" dx="0" dy="2"/>
		<move segment="beard_undernose" node="1" dx="0" dy="2"/>
		<move segment="beard_undernose" node="2" dx="0" dy="2"/>
		<move segment="beard_undernose" node="3" dx="0" dy="2"/>
		<move segment="beard_cheek_line" node="2" dx="0" dy="0.07"/>
		<move segment="beard_edge_1" node="2" dx="0" dy="0.08"/>
		<move segment="beard_edge_1" node="3" dx="0" dy="0.26"/>
		<move segment="beard_edge_2" node="0" dx="0" dy="0.26"/>
		<move segment="beard_edge_2" node="1" dx="0" dy="0.5"/>
		<move segment="beard_edge_2" node="2" dx="0" dy="0.86"/>
		<move segment="beard_edge_2" node="3" dx="0" dy="1.37"/>
		<move segment="beard_edge_3" node="0" dx="0" dy="1.37"/>
		<move segment="beard_edge_3" node="1" dx="0" dy="2.05"/>
		<move segment="beard_edge_3" node="2" dx="0" dy="2.92"/>
		<move segment="beard_edge_3" node="3" dx="0" dy="4"/>
		<move segment="beard_edge_4" node="0" dx="0" dy="4"/>
		<move segment="beard_edge_4" node="1" dx="0.35" dy="3.36"/>
		<move segment="beard_edge_4" node="2" dx="0.44" dy="2.52"/>
		<move segment="beard_edge_4" node="3" dx="0.38" dy="1.63"/>
		<move segment="beard_edge_5" node="0" dx="0.38" dy="1.63"/>
		<move segment="beard_edge_5" node="1" dx="0.22" dy="0.81"/>
		<move segment="beard_edge_5" node="2" dx="0.07" dy="0"/>
		<move segment="beard_underlip" node="0" dx="0" dy="-1.5"/>
		<move segment="beard_underlip" node="1" dx="0" dy="-1.5"/>
		<move segment="beard_underlip" node="2" dx="0" dy="-1"/>
		<move segment="stubble_undernose" node="0" dx="0" dy="2"/>
		<move segment="stubble_undernose" node="1" dx="0" dy="2"/>
		<move segment="stubble_undernose" node="2" dx="0" dy="2"/>
		<move segment="stubble_undernose" node="3" dx="0" dy="2"/>
		<move segment="stubble_cheek_line" node="2" dx="0" dy="0.07"/>
		<move segment="stubble_edge_1" node="2" dx="0" dy="0.08"/>
		<move segment="stubble_edge_1" node="3" dx="0" dy="0.26"/>
		<move segment="stubble_edge_2" node="0" dx="0" dy="0.26"/>
		<move segment="stubble_edge_2" node="1" dx="0" dy="0.5"/>
		<move segment="stubble_edge_2" node="2" dx="0" dy="0.86"/>
		<move segment="stubble_edge_2" node="3" dx="0" dy="1.37"/>
		<move segment="stubble_edge_3" node="0" dx="0" dy="1.37"/>
		<move segment="stubble_edge_3" node="1" dx="0" dy="2.05"/>
		<move segment="stubble_edge_3" node="2" dx="0" dy="2.92"/>
		<move segment="stubble_edge_3" node="3" dx="0" dy="4"/>
		<move segment="stubble_edge_4" node="0" dx="0" dy="4"/>
		<move segment="stubble_edge_4" node="1" dx="0.35" dy="3.36"/>
		<move segment="stubble_edge_4" node="2" dx="0.44" dy="2.52"/>
		<move segment="stubble_edge_4" node="3" dx="0.38" dy="1.63"/>
		<move segment="stubble_edge_5" node="0" dx="0.38" dy="1.63"/>
		<move segment="stubble_edge_5" node="1" dx="0.22" dy="0.81"/>
		<move segment="stubble_edge_5" node="2" dx="0.07" dy="0"/>
		<move segment="stubble_underlip" node="0" dx="0" dy="-1.5"/>
		<move segment="stubble_underlip" node="1" dx="0" dy="-1.5"/>
		<move segment="stubble_underlip" node="2" dx="0" dy="-1"/>
		<move segment="goatee_undernose" node="0" dx="0" dy="2"/>
		<move segment="goatee_undernose" node="1" dx="0" dy="2"/>
		<move segment="goatee_undernose" node="2" dx="0" dy="2"/>
		<move segment="goatee_undernose" node="3" dx="0" dy="2"/>
		<move segment="goatee_chin" node="0" dx="0.09" dy="0.42"/>
		<move segment="goatee_chin" node="1" dx="0.29" dy="1.15"/>
		<move segment="goatee_chin" node="2" dx="0.13" dy="0"/>
		<move segment="goatee_underlip" node="0" dx="0" dy="-1.5"/>
		<move segment="goatee_underlip" node="1" dx="0" dy="-1.5"/>
		<move segment="goatee_underlip" node="2" dx="0" dy="-1"/>
		<move segment="moustache_top" node="0" dx="0" dy="2"/>
		<move segment="moustache_top" node="1" dx="0" dy="2"/>
		<move segment="moustache_top" node="2" dx="0" dy="2"/>
		<!-- /styles -->
	</morph>
</facedata>
