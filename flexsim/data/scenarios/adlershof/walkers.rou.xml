<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 10:40:28.880954 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="flex.net.xml"/>
    <output-trip-file value="walkers.rou.xml"/>
    <persons value="True"/>
    <prefix value="pw"/>
    <max-distance value="800.0"/>
    <end value="600.0"/>
    <period value="3.0"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <person id="pw0" depart="0.00">
        <walk from="-579026240#0" to="-318210378#3"/>
    </person>
    <person id="pw1" depart="3.00">
        <walk from="142575688#6" to="-142575655#1"/>
    </person>
    <person id="pw2" depart="6.00">
        <walk from="-137482783#1" to="-302944175#1"/>
    </person>
    <person id="pw3" depart="9.00">
        <walk from="26991766#9" to="149670382"/>
    </person>
    <person id="pw4" depart="12.00">
        <walk from="-318210373#0" to="246099080"/>
    </person>
    <person id="pw5" depart="15.00">
        <walk from="521731434" to="-114207229"/>
    </person>
    <person id="pw6" depart="18.00">
        <walk from="116344154" to="-190083610"/>
    </person>
    <person id="pw7" depart="21.00">
        <walk from="670062936#0" to="116342223"/>
    </person>
    <person id="pw8" depart="24.00">
        <walk from="-142575734#3" to="-142598710#0"/>
    </person>
    <person id="pw9" depart="27.00">
        <walk from="578659318#0" to="257072321#7"/>
    </person>
    <person id="pw10" depart="30.00">
        <walk from="521731432" to="38160001#1"/>
    </person>
    <person id="pw11" depart="33.00">
        <walk from="147859763#8" to="71596029#1"/>
    </person>
    <person id="pw12" depart="36.00">
        <walk from="140162597" to="158236381"/>
    </person>
    <person id="pw13" depart="39.00">
        <walk from="543074343#1" to="25944603#2"/>
    </person>
    <person id="pw14" depart="42.00">
        <walk from="578659364" to="230625606#1"/>
    </person>
    <person id="pw15" depart="45.00">
        <walk from="328288208" to="-142575661#1"/>
    </person>
    <person id="pw16" depart="48.00">
        <walk from="-143308497#1" to="-579269912"/>
    </person>
    <person id="pw17" depart="51.00">
        <walk from="134100873" to="-314415495#16"/>
    </person>
    <person id="pw18" depart="54.00">
        <walk from="-52081075#7" to="647077427#0"/>
    </person>
    <person id="pw19" depart="57.00">
        <walk from="26991766#3" to="257131027"/>
    </person>
    <person id="pw20" depart="60.00">
        <walk from="-25728863#0" to="38160001#0"/>
    </person>
    <person id="pw21" depart="63.00">
        <walk from="55939167#2" to="45875459#4"/>
    </person>
    <person id="pw22" depart="66.00">
        <walk from="-328288208" to="-142575655#6"/>
    </person>
    <person id="pw23" depart="69.00">
        <walk from="581635147#0" to="114285336"/>
    </person>
    <person id="pw24" depart="72.00">
        <walk from="630078136" to="142575721#1"/>
    </person>
    <person id="pw25" depart="75.00">
        <walk from="-52081075#2" to="-40636828#0"/>
    </person>
    <person id="pw26" depart="78.00">
        <walk from="180789857#13" to="-520414189"/>
    </person>
    <person id="pw27" depart="81.00">
        <walk from="142575661#1" to="-318210371#1"/>
    </person>
    <person id="pw28" depart="84.00">
        <walk from="92914055#2" to="143308600#1"/>
    </person>
    <person id="pw29" depart="87.00">
        <walk from="-143308523#1" to="26004868#1"/>
    </person>
    <person id="pw30" depart="90.00">
        <walk from="518680733" to="142575688#7"/>
    </person>
    <person id="pw31" depart="93.00">
        <walk from="-115227682#1" to="357043349#0"/>
    </person>
    <person id="pw32" depart="96.00">
        <walk from="-52081075#7" to="26843019#1"/>
    </person>
    <person id="pw33" depart="99.00">
        <walk from="-143308527#3" to="142575693#5"/>
    </person>
    <person id="pw34" depart="102.00">
        <walk from="142575710#3" to="670062907#6"/>
    </person>
    <person id="pw35" depart="105.00">
        <walk from="581635146#1" to="-52080655#2"/>
    </person>
    <person id="pw36" depart="108.00">
        <walk from="143308546#5" to="-26816590#0"/>
    </person>
    <person id="pw37" depart="111.00">
        <walk from="257131026" to="-174657432"/>
    </person>
    <person id="pw38" depart="114.00">
        <walk from="-128643749" to="630078162#9"/>
    </person>
    <person id="pw39" depart="117.00">
        <walk from="581636334" to="55652793#1"/>
    </person>
    <person id="pw40" depart="120.00">
        <walk from="114033009" to="-142575687#1"/>
    </person>
    <person id="pw41" depart="123.00">
        <walk from="581636333" to="653450472#0"/>
    </person>
    <person id="pw42" depart="126.00">
        <walk from="-142575710#5" to="143308527#1"/>
    </person>
    <person id="pw43" depart="129.00">
        <walk from="-142575700#1" to="412992935#2"/>
    </person>
    <person id="pw44" depart="132.00">
        <walk from="424689981" to="-143482770#0"/>
    </person>
    <person id="pw45" depart="135.00">
        <walk from="143308493#3" to="156294408"/>
    </person>
    <person id="pw46" depart="138.00">
        <walk from="-52081075#2" to="579269929"/>
    </person>
    <person id="pw47" depart="141.00">
        <walk from="147859765#5" to="38160001#1"/>
    </person>
    <person id="pw48" depart="144.00">
        <walk from="-31100755#0" to="114188647"/>
    </person>
    <person id="pw49" depart="147.00">
        <walk from="85088379" to="26991766#9"/>
    </person>
    <person id="pw50" depart="150.00">
        <walk from="142575695#2" to="143308646"/>
    </person>
    <person id="pw51" depart="153.00">
        <walk from="-143308643" to="-318210394#0"/>
    </person>
    <person id="pw52" depart="156.00">
        <walk from="116343628#0" to="246099078"/>
    </person>
    <person id="pw53" depart="159.00">
        <walk from="-328288211#1" to="-318210373#0"/>
    </person>
    <person id="pw54" depart="162.00">
        <walk from="-142575701#0" to="26815978#0"/>
    </person>
    <person id="pw55" depart="165.00">
        <walk from="-328288208" to="630078116"/>
    </person>
    <person id="pw56" depart="168.00">
        <walk from="578659352#1" to="-142575701#0"/>
    </person>
    <person id="pw57" depart="171.00">
        <walk from="-314415495#8" to="-147859763#2"/>
    </person>
    <person id="pw58" depart="174.00">
        <walk from="521731433#0" to="-26991766#5"/>
    </person>
    <person id="pw59" depart="177.00">
        <walk from="-142598710#0" to="142575692#5"/>
    </person>
    <person id="pw60" depart="180.00">
        <walk from="142575689" to="142575737#1"/>
    </person>
    <person id="pw61" depart="183.00">
        <walk from="38160001#0" to="31344738#0"/>
    </person>
    <person id="pw62" depart="186.00">
        <walk from="142575667#0" to="116343628#2"/>
    </person>
    <person id="pw63" depart="189.00">
        <walk from="578659364" to="-40985813#1"/>
    </person>
    <person id="pw64" depart="192.00">
        <walk from="-26991766#5" to="142575704#4"/>
    </person>
    <person id="pw65" depart="195.00">
        <walk from="142575688#6" to="-579269929"/>
    </person>
    <person id="pw66" depart="198.00">
        <walk from="142575704#11" to="578659364"/>
    </person>
    <person id="pw67" depart="201.00">
        <walk from="92914055#5" to="558305349#2"/>
    </person>
    <person id="pw68" depart="204.00">
        <walk from="71028774#0" to="630078162#4"/>
    </person>
    <person id="pw69" depart="207.00">
        <walk from="578659318#2" to="-24733617#2"/>
    </person>
    <person id="pw70" depart="210.00">
        <walk from="143308527#0" to="-314415495#8"/>
    </person>
    <person id="pw71" depart="213.00">
        <walk from="142575662#0" to="-142575688#0"/>
    </person>
    <person id="pw72" depart="216.00">
        <walk from="140162598" to="81096597#1"/>
    </person>
    <person id="pw73" depart="219.00">
        <walk from="-52081075#3" to="47765615#0"/>
    </person>
    <person id="pw74" depart="222.00">
        <walk from="142575710#5" to="142575688#8"/>
    </person>
    <person id="pw75" depart="225.00">
        <walk from="670062936#0" to="92914038#0"/>
    </person>
    <person id="pw76" depart="228.00">
        <walk from="-190083608#2" to="-71595991"/>
    </person>
    <person id="pw77" depart="231.00">
        <walk from="-142575684#5" to="239335492#0"/>
    </person>
    <person id="pw78" depart="234.00">
        <walk from="143308549#1" to="578659323#1"/>
    </person>
    <person id="pw79" depart="237.00">
        <walk from="-20553015" to="70130303"/>
    </person>
    <person id="pw80" depart="240.00">
        <walk from="-142575704#7" to="-26843133"/>
    </person>
    <person id="pw81" depart="243.00">
        <walk from="24733698#1" to="313964778#1"/>
    </person>
    <person id="pw82" depart="246.00">
        <walk from="24733698#0" to="259466417#0"/>
    </person>
    <person id="pw83" depart="249.00">
        <walk from="143308687" to="630078181#3"/>
    </person>
    <person id="pw84" depart="252.00">
        <walk from="312889498" to="114024900"/>
    </person>
    <person id="pw85" depart="255.00">
        <walk from="114285341#0" to="403442276#1"/>
    </person>
    <person id="pw86" depart="258.00">
        <walk from="-142575704#0" to="142575721#0"/>
    </person>
    <person id="pw87" depart="261.00">
        <walk from="92914055#4" to="92914038#1"/>
    </person>
    <person id="pw88" depart="264.00">
        <walk from="-142575704#1" to="-314415495#6"/>
    </person>
    <person id="pw89" depart="267.00">
        <walk from="-52081075#3" to="630078181#0"/>
    </person>
    <person id="pw90" depart="270.00">
        <walk from="581944420" to="581636336"/>
    </person>
    <person id="pw91" depart="273.00">
        <walk from="558305348#0" to="328287315"/>
    </person>
    <person id="pw92" depart="276.00">
        <walk from="259433182#2" to="81096606#0"/>
    </person>
    <person id="pw93" depart="279.00">
        <walk from="302943908#1" to="-114692703#1"/>
    </person>
    <person id="pw94" depart="282.00">
        <walk from="312192824" to="647077429#0"/>
    </person>
    <person id="pw95" depart="285.00">
        <walk from="-147859763#5" to="-143308562#4"/>
    </person>
    <person id="pw96" depart="288.00">
        <walk from="-143308521#5" to="161788772"/>
    </person>
    <person id="pw97" depart="291.00">
        <walk from="-558307102#0" to="257072321#9"/>
    </person>
    <person id="pw98" depart="294.00">
        <walk from="33690600" to="-31344737#0"/>
    </person>
    <person id="pw99" depart="297.00">
        <walk from="26816413#1" to="-52081075#10"/>
    </person>
    <person id="pw100" depart="300.00">
        <walk from="143308527#7" to="630078116"/>
    </person>
    <person id="pw101" depart="303.00">
        <walk from="142575689" to="-579026242"/>
    </person>
    <person id="pw102" depart="306.00">
        <walk from="-114024903#4" to="45642424#0"/>
    </person>
    <person id="pw103" depart="309.00">
        <walk from="26816737#0" to="-503159211"/>
    </person>
    <person id="pw104" depart="312.00">
        <walk from="142575691#0" to="-114952399#0"/>
    </person>
    <person id="pw105" depart="315.00">
        <walk from="-142575704#14" to="583563966#0"/>
    </person>
    <person id="pw106" depart="318.00">
        <walk from="630078112#1" to="149670384#1"/>
    </person>
    <person id="pw107" depart="321.00">
        <walk from="558305349#0" to="23925124#0"/>
    </person>
    <person id="pw108" depart="324.00">
        <walk from="617443825#0" to="-314415495#18"/>
    </person>
    <person id="pw109" depart="327.00">
        <walk from="-40985814#0" to="-143308505#1"/>
    </person>
    <person id="pw110" depart="330.00">
        <walk from="461093306#1" to="583563975"/>
    </person>
    <person id="pw111" depart="333.00">
        <walk from="142575674#2" to="259466417#2"/>
    </person>
    <person id="pw112" depart="336.00">
        <walk from="53021664#1" to="582467484#1"/>
    </person>
    <person id="pw113" depart="339.00">
        <walk from="-135777010#4" to="397678493#1"/>
    </person>
    <person id="pw114" depart="342.00">
        <walk from="53021664#1" to="-52081075#7"/>
    </person>
    <person id="pw115" depart="345.00">
        <walk from="579269929" to="578659350#0"/>
    </person>
    <person id="pw116" depart="348.00">
        <walk from="-318210378#2" to="540223976"/>
    </person>
    <person id="pw117" depart="351.00">
        <walk from="142575726#2" to="114024906"/>
    </person>
    <person id="pw118" depart="354.00">
        <walk from="-135777010#2" to="-284401908"/>
    </person>
    <person id="pw119" depart="357.00">
        <walk from="115080507" to="579026208#1"/>
    </person>
    <person id="pw120" depart="360.00">
        <walk from="26843019#2" to="142575661#2"/>
    </person>
    <person id="pw121" depart="363.00">
        <walk from="81096580#2" to="147859763#8"/>
    </person>
    <person id="pw122" depart="366.00">
        <walk from="71028777#0" to="-26816590#0"/>
    </person>
    <person id="pw123" depart="369.00">
        <walk from="70130344" to="-52081075#3"/>
    </person>
    <person id="pw124" depart="372.00">
        <walk from="-143308521#8" to="142575693#5"/>
    </person>
    <person id="pw125" depart="375.00">
        <walk from="38160000" to="114207232"/>
    </person>
    <person id="pw126" depart="378.00">
        <walk from="142575655#6" to="230625606#0"/>
    </person>
    <person id="pw127" depart="381.00">
        <walk from="-45642428" to="329733348"/>
    </person>
    <person id="pw128" depart="384.00">
        <walk from="-114024903#1" to="630078162#3"/>
    </person>
    <person id="pw129" depart="387.00">
        <walk from="147859765#4" to="356766925"/>
    </person>
    <person id="pw130" depart="390.00">
        <walk from="397678500#1" to="312192842#3"/>
    </person>
    <person id="pw131" depart="393.00">
        <walk from="131910730" to="-142575700#2"/>
    </person>
    <person id="pw132" depart="396.00">
        <walk from="312192832#0" to="115092088#3"/>
    </person>
    <person id="pw133" depart="399.00">
        <walk from="114188637" to="142575677#2"/>
    </person>
    <person id="pw134" depart="402.00">
        <walk from="-143482765#0" to="142575688#3"/>
    </person>
    <person id="pw135" depart="405.00">
        <walk from="630078110" to="25944590#3"/>
    </person>
    <person id="pw136" depart="408.00">
        <walk from="114024901" to="155846073"/>
    </person>
    <person id="pw137" depart="411.00">
        <walk from="142575692#2" to="231626696"/>
    </person>
    <person id="pw138" depart="414.00">
        <walk from="302943909#2" to="142575734#4"/>
    </person>
    <person id="pw139" depart="417.00">
        <walk from="142575704#0" to="-314415495#7"/>
    </person>
    <person id="pw140" depart="420.00">
        <walk from="143308491" to="617755663"/>
    </person>
    <person id="pw141" depart="423.00">
        <walk from="52080902#3" to="-24733698#1"/>
    </person>
    <person id="pw142" depart="426.00">
        <walk from="-142575710#4" to="143308628"/>
    </person>
    <person id="pw143" depart="429.00">
        <walk from="26816063" to="115921101#1"/>
    </person>
    <person id="pw144" depart="432.00">
        <walk from="540223981#1" to="403442276#0"/>
    </person>
    <person id="pw145" depart="435.00">
        <walk from="578659320#1" to="-142575704#0"/>
    </person>
    <person id="pw146" depart="438.00">
        <walk from="142575686#1" to="26004966#2"/>
    </person>
    <person id="pw147" depart="441.00">
        <walk from="-28888490#2" to="318210395"/>
    </person>
    <person id="pw148" depart="444.00">
        <walk from="143308542#4" to="-397678483"/>
    </person>
    <person id="pw149" depart="447.00">
        <walk from="302944175#1" to="-114207225"/>
    </person>
    <person id="pw150" depart="450.00">
        <walk from="403442276#0" to="45642416#1"/>
    </person>
    <person id="pw151" depart="453.00">
        <walk from="-143308521#4" to="142575690#3"/>
    </person>
    <person id="pw152" depart="456.00">
        <walk from="-26816063" to="670062936#1"/>
    </person>
    <person id="pw153" depart="459.00">
        <walk from="312192838#1" to="81096606#2"/>
    </person>
    <person id="pw154" depart="462.00">
        <walk from="24791992" to="670062902#2"/>
    </person>
    <person id="pw155" depart="465.00">
        <walk from="143308493#2" to="-47765623#0"/>
    </person>
    <person id="pw156" depart="468.00">
        <walk from="26004868#0" to="-578917008"/>
    </person>
    <person id="pw157" depart="471.00">
        <walk from="-142575704#18" to="-616846342"/>
    </person>
    <person id="pw158" depart="474.00">
        <walk from="148960375" to="-147859765#5"/>
    </person>
    <person id="pw159" depart="477.00">
        <walk from="-331121198" to="318210378#4"/>
    </person>
    <person id="pw160" depart="480.00">
        <walk from="328398944" to="-142575688#8"/>
    </person>
    <person id="pw161" depart="483.00">
        <walk from="142575688#3" to="630078115"/>
    </person>
    <person id="pw162" depart="486.00">
        <walk from="239335492#0" to="318210394#0"/>
    </person>
    <person id="pw163" depart="489.00">
        <walk from="578659323#2" to="670062907#6"/>
    </person>
    <person id="pw164" depart="492.00">
        <walk from="151270229#1" to="257072321#6"/>
    </person>
    <person id="pw165" depart="495.00">
        <walk from="142575694#1" to="-142575655#0"/>
    </person>
    <person id="pw166" depart="498.00">
        <walk from="116024345" to="314415495#13"/>
    </person>
    <person id="pw167" depart="501.00">
        <walk from="142575673#0" to="-24733617#0"/>
    </person>
    <person id="pw168" depart="504.00">
        <walk from="142575737#2" to="-143482765#1"/>
    </person>
    <person id="pw169" depart="507.00">
        <walk from="142575656#9" to="180789857#4"/>
    </person>
    <person id="pw170" depart="510.00">
        <walk from="-137483014" to="26991669#1"/>
    </person>
    <person id="pw171" depart="513.00">
        <walk from="-147859763#9" to="142575728"/>
    </person>
    <person id="pw172" depart="516.00">
        <walk from="414563781" to="140162598"/>
    </person>
    <person id="pw173" depart="519.00">
        <walk from="-45642416#0" to="-142575708#1"/>
    </person>
    <person id="pw174" depart="522.00">
        <walk from="-128643749" to="147859766"/>
    </person>
    <person id="pw175" depart="525.00">
        <walk from="92914084" to="122868962"/>
    </person>
    <person id="pw176" depart="528.00">
        <walk from="26991766#9" to="461514282#0"/>
    </person>
    <person id="pw177" depart="531.00">
        <walk from="28888490#1" to="40636828#0"/>
    </person>
    <person id="pw178" depart="534.00">
        <walk from="-133858466" to="-174657429"/>
    </person>
    <person id="pw179" depart="537.00">
        <walk from="-24733697#1" to="257131023"/>
    </person>
    <person id="pw180" depart="540.00">
        <walk from="-143308521#7" to="-135777010#5"/>
    </person>
    <person id="pw181" depart="543.00">
        <walk from="114207225" to="314415495#10"/>
    </person>
    <person id="pw182" depart="546.00">
        <walk from="318210373#0" to="26004868#1"/>
    </person>
    <person id="pw183" depart="549.00">
        <walk from="-143308505#0" to="45642431#0"/>
    </person>
    <person id="pw184" depart="552.00">
        <walk from="578659320#2" to="257072321#11"/>
    </person>
    <person id="pw185" depart="555.00">
        <walk from="-143308646" to="81096589#0"/>
    </person>
    <person id="pw186" depart="558.00">
        <walk from="465634676" to="122868956"/>
    </person>
    <person id="pw187" depart="561.00">
        <walk from="142575691#1" to="134100873"/>
    </person>
    <person id="pw188" depart="564.00">
        <walk from="-143308521#3" to="70130303"/>
    </person>
    <person id="pw189" depart="567.00">
        <walk from="26816590#0" to="543074343#0"/>
    </person>
    <person id="pw190" depart="570.00">
        <walk from="328398947" to="142575694#1"/>
    </person>
    <person id="pw191" depart="573.00">
        <walk from="397678488" to="70139065"/>
    </person>
    <person id="pw192" depart="576.00">
        <walk from="147859765#2" to="143308521#8"/>
    </person>
    <person id="pw193" depart="579.00">
        <walk from="142575694#1" to="38507369#3"/>
    </person>
    <person id="pw194" depart="582.00">
        <walk from="142575734#3" to="25728863#1"/>
    </person>
    <person id="pw195" depart="585.00">
        <walk from="116344154" to="581636340"/>
    </person>
    <person id="pw196" depart="588.00">
        <walk from="326994261#0" to="-579026241"/>
    </person>
    <person id="pw197" depart="591.00">
        <walk from="-114952399#0" to="653450474"/>
    </person>
    <person id="pw198" depart="594.00">
        <walk from="-142575710#5" to="357043348"/>
    </person>
    <person id="pw199" depart="597.00">
        <walk from="143308527#7" to="412992929#0"/>
    </person>
</routes>
