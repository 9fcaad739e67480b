<?xml version="1.0" encoding="UTF-8"?>
<facedata>
	<emotion id="e_joy" label="joy">
		<addinfluence group="mouth" muscle="zygomaticus_major">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="orbicularis_oculi">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.96"/><param exponent="2" value="-0.36"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="levator_palpebrae">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="-0.192"/><param exponent="2" value="0.072"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="jaw">
			<mapping type="sine"><values x0="0.3" x1="1" y0="0" y1="0.4"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="levator_labii">
			<mapping type="sine"><values x0="0.3" x1="1" y0="0" y1="0.35"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="nasolabial_folds">
			<mapping type="sine"><values x0="0" x1="0.85" y0="0" y1="1"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="crows_feet">
			<mapping type="sine"><values x0="0.3" x1="1" y0="0" y1="1"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="lowerlid_lines">
			<mapping type="sine"><values x0="0.2" x1="1" y0="0" y1="1"/></mapping>
		</addinfluence>
	</emotion>
	<emotion id="e_sadness" label="sadness">
		<addinfluence group="brow" muscle="frontalis_medial">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="brow" muscle="corrugator">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.64"/><param exponent="2" value="-0.24"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="levator_palpebrae">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="-0.4"/><param exponent="2" value="0.15"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="depressor_anguli_oris">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="mentalis">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="2.4"/><param exponent="2" value="-1.8"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="jaw">
			<mapping type="sine"><values x0="0.65" x1="1" y0="0" y1="0.45"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="depressor_labii">
			<mapping type="sine"><values x0="0.6" x1="1" y0="0" y1="0.8"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="forehead_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.28"/><param exponent="2" value="-0.48"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="chin_dimples">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="2.4"/><param exponent="2" value="-1.6"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="glabella_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.48"/><param exponent="2" value="-0.18"/></mapping>
		</addinfluence>
	</emotion>
	<emotion id="e_surprise" label="surprise">
		<addinfluence group="brow" muscle="frontalis_medial">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="brow" muscle="frontalis_lateral">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="levator_palpebrae" priority="3">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.8"/><param exponent="2" value="-0.3"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="jaw">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.36"/><param exponent="2" value="-0.51"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="orbicularis_oris">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.44"/><param exponent="2" value="-0.54"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="levator_labii">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.72"/><param exponent="2" value="-0.27"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="forehead_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
	</emotion>
	<emotion id="e_fear" label="fear">
		<addinfluence group="brow" muscle="frontalis_medial">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="brow" muscle="frontalis_lateral">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.32"/><param exponent="2" value="-0.12"/></mapping>
		</addinfluence>
		<addinfluence group="brow" muscle="corrugator">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.12"/><param exponent="2" value="-0.42"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="levator_palpebrae" priority="2">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.72"/><param exponent="2" value="-0.27"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="orbicularis_oculi">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.48"/><param exponent="2" value="-0.18"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="risorius">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="jaw">
			<mapping type="sine"><values x0="0.2" x1="1" y0="0" y1="0.4"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="depressor_labii">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.12"/><param exponent="2" value="-0.42"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="forehead_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.28"/><param exponent="2" value="-0.48"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="glabella_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.64"/><param exponent="2" value="-0.24"/></mapping>
		</addinfluence>
	</emotion>
	<emotion id="e_anger" label="anger">
		<addinfluence group="brow" muscle="corrugator" priority="2">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="brow" muscle="frontalis_lateral">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.24"/><param exponent="2" value="-0.09"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="levator_palpebrae">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.24"/><param exponent="2" value="-0.09"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="orbicularis_oculi">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.56"/><param exponent="2" value="-0.21"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="orbicularis_oris">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="2.8"/><param exponent="2" value="-2.2"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="levator_labii">
			<mapping type="sine"><values x0="0.55" x1="1" y0="0" y1="0.9"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="depressor_labii">
			<mapping type="sine"><values x0="0.55" x1="1" y0="0" y1="1"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="risorius">
			<mapping type="sine"><values x0="0.5" x1="1" y0="0" y1="0.6"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="depressor_anguli_oris">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.72"/><param exponent="2" value="-0.27"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="glabella_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
	</emotion>
	<emotion id="e_disgust" label="disgust">
		<addinfluence group="mouth" muscle="levator_labii">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="brow" muscle="corrugator">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.88"/><param exponent="2" value="-0.33"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="orbicularis_oculi">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.88"/><param exponent="2" value="-0.33"/></mapping>
		</addinfluence>
		<addinfluence group="eye" muscle="levator_palpebrae">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="-0.192"/><param exponent="2" value="0.072"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="depressor_anguli_oris">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.56"/><param exponent="2" value="-0.21"/></mapping>
		</addinfluence>
		<addinfluence group="mouth" muscle="mentalis">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.48"/><param exponent="2" value="-0.18"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="nose_wrinkles">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="nasolabial_folds">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="1.6"/><param exponent="2" value="-0.6"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="glabella_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.96"/><param exponent="2" value="-0.36"/></mapping>
		</addinfluence>
		<addinfluence group="wrinkle" muscle="lowerlid_lines">
			<mapping type="polynomial"><values x0="0"/><param exponent="1" value="0.64"/><param exponent="2" value="-0.24"/></mapping>
		</addinfluence>
	</emotion>
</facedata>
