<?xml version="1.0" encoding="UTF-8"?>

<rcr:map xmlns:rcr="urn:roborescue:map:gml" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:gml="http://www.opengis.net/gml">
  <rcr:nodelist>
    <gml:Node gml:id="1"><gml:pointProperty><gml:Point><gml:coordinates>0.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="2"><gml:pointProperty><gml:Point><gml:coordinates>10.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="3"><gml:pointProperty><gml:Point><gml:coordinates>10.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="4"><gml:pointProperty><gml:Point><gml:coordinates>0.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="5"><gml:pointProperty><gml:Point><gml:coordinates>20.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="6"><gml:pointProperty><gml:Point><gml:coordinates>20.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="7"><gml:pointProperty><gml:Point><gml:coordinates>30.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="8"><gml:pointProperty><gml:Point><gml:coordinates>30.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="9"><gml:pointProperty><gml:Point><gml:coordinates>40.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="10"><gml:pointProperty><gml:Point><gml:coordinates>40.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="11"><gml:pointProperty><gml:Point><gml:coordinates>50.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="12"><gml:pointProperty><gml:Point><gml:coordinates>50.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="13"><gml:pointProperty><gml:Point><gml:coordinates>60.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="14"><gml:pointProperty><gml:Point><gml:coordinates>60.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="15"><gml:pointProperty><gml:Point><gml:coordinates>70.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="16"><gml:pointProperty><gml:Point><gml:coordinates>70.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="17"><gml:pointProperty><gml:Point><gml:coordinates>80.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="18"><gml:pointProperty><gml:Point><gml:coordinates>80.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="19"><gml:pointProperty><gml:Point><gml:coordinates>90.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="20"><gml:pointProperty><gml:Point><gml:coordinates>90.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="21"><gml:pointProperty><gml:Point><gml:coordinates>100.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="22"><gml:pointProperty><gml:Point><gml:coordinates>100.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="23"><gml:pointProperty><gml:Point><gml:coordinates>110.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="24"><gml:pointProperty><gml:Point><gml:coordinates>110.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="25"><gml:pointProperty><gml:Point><gml:coordinates>120.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="26"><gml:pointProperty><gml:Point><gml:coordinates>120.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="27"><gml:pointProperty><gml:Point><gml:coordinates>130.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="28"><gml:pointProperty><gml:Point><gml:coordinates>130.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="29"><gml:pointProperty><gml:Point><gml:coordinates>140.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="30"><gml:pointProperty><gml:Point><gml:coordinates>140.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="31"><gml:pointProperty><gml:Point><gml:coordinates>150.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="32"><gml:pointProperty><gml:Point><gml:coordinates>150.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="33"><gml:pointProperty><gml:Point><gml:coordinates>160.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="34"><gml:pointProperty><gml:Point><gml:coordinates>160.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="35"><gml:pointProperty><gml:Point><gml:coordinates>170.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="36"><gml:pointProperty><gml:Point><gml:coordinates>170.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="37"><gml:pointProperty><gml:Point><gml:coordinates>180.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="38"><gml:pointProperty><gml:Point><gml:coordinates>180.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="39"><gml:pointProperty><gml:Point><gml:coordinates>190.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="40"><gml:pointProperty><gml:Point><gml:coordinates>190.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="41"><gml:pointProperty><gml:Point><gml:coordinates>200.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="42"><gml:pointProperty><gml:Point><gml:coordinates>200.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="43"><gml:pointProperty><gml:Point><gml:coordinates>210.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="44"><gml:pointProperty><gml:Point><gml:coordinates>210.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="45"><gml:pointProperty><gml:Point><gml:coordinates>220.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="46"><gml:pointProperty><gml:Point><gml:coordinates>220.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="47"><gml:pointProperty><gml:Point><gml:coordinates>230.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="48"><gml:pointProperty><gml:Point><gml:coordinates>230.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="49"><gml:pointProperty><gml:Point><gml:coordinates>240.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="50"><gml:pointProperty><gml:Point><gml:coordinates>240.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="51"><gml:pointProperty><gml:Point><gml:coordinates>250.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="52"><gml:pointProperty><gml:Point><gml:coordinates>250.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="53"><gml:pointProperty><gml:Point><gml:coordinates>260.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="54"><gml:pointProperty><gml:Point><gml:coordinates>260.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="55"><gml:pointProperty><gml:Point><gml:coordinates>270.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="56"><gml:pointProperty><gml:Point><gml:coordinates>270.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="57"><gml:pointProperty><gml:Point><gml:coordinates>280.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="58"><gml:pointProperty><gml:Point><gml:coordinates>280.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="59"><gml:pointProperty><gml:Point><gml:coordinates>290.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="60"><gml:pointProperty><gml:Point><gml:coordinates>290.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="61"><gml:pointProperty><gml:Point><gml:coordinates>300.000,0.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="62"><gml:pointProperty><gml:Point><gml:coordinates>300.000,10.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="63"><gml:pointProperty><gml:Point><gml:coordinates>100.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="64"><gml:pointProperty><gml:Point><gml:coordinates>90.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="65"><gml:pointProperty><gml:Point><gml:coordinates>100.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="66"><gml:pointProperty><gml:Point><gml:coordinates>90.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="67"><gml:pointProperty><gml:Point><gml:coordinates>100.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="68"><gml:pointProperty><gml:Point><gml:coordinates>90.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="69"><gml:pointProperty><gml:Point><gml:coordinates>100.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="70"><gml:pointProperty><gml:Point><gml:coordinates>90.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="71"><gml:pointProperty><gml:Point><gml:coordinates>100.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="72"><gml:pointProperty><gml:Point><gml:coordinates>90.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="73"><gml:pointProperty><gml:Point><gml:coordinates>100.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="74"><gml:pointProperty><gml:Point><gml:coordinates>90.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="75"><gml:pointProperty><gml:Point><gml:coordinates>100.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="76"><gml:pointProperty><gml:Point><gml:coordinates>90.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="77"><gml:pointProperty><gml:Point><gml:coordinates>100.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="78"><gml:pointProperty><gml:Point><gml:coordinates>90.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="79"><gml:pointProperty><gml:Point><gml:coordinates>100.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="80"><gml:pointProperty><gml:Point><gml:coordinates>90.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="81"><gml:pointProperty><gml:Point><gml:coordinates>100.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="82"><gml:pointProperty><gml:Point><gml:coordinates>90.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="83"><gml:pointProperty><gml:Point><gml:coordinates>220.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="84"><gml:pointProperty><gml:Point><gml:coordinates>210.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="85"><gml:pointProperty><gml:Point><gml:coordinates>220.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="86"><gml:pointProperty><gml:Point><gml:coordinates>210.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="87"><gml:pointProperty><gml:Point><gml:coordinates>220.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="88"><gml:pointProperty><gml:Point><gml:coordinates>210.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="89"><gml:pointProperty><gml:Point><gml:coordinates>220.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="90"><gml:pointProperty><gml:Point><gml:coordinates>210.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="91"><gml:pointProperty><gml:Point><gml:coordinates>220.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="92"><gml:pointProperty><gml:Point><gml:coordinates>210.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="93"><gml:pointProperty><gml:Point><gml:coordinates>220.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="94"><gml:pointProperty><gml:Point><gml:coordinates>210.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="95"><gml:pointProperty><gml:Point><gml:coordinates>220.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="96"><gml:pointProperty><gml:Point><gml:coordinates>210.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="97"><gml:pointProperty><gml:Point><gml:coordinates>220.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="98"><gml:pointProperty><gml:Point><gml:coordinates>210.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="99"><gml:pointProperty><gml:Point><gml:coordinates>220.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="100"><gml:pointProperty><gml:Point><gml:coordinates>210.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="101"><gml:pointProperty><gml:Point><gml:coordinates>220.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="102"><gml:pointProperty><gml:Point><gml:coordinates>210.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="103"><gml:pointProperty><gml:Point><gml:coordinates>160.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="104"><gml:pointProperty><gml:Point><gml:coordinates>150.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="105"><gml:pointProperty><gml:Point><gml:coordinates>160.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="106"><gml:pointProperty><gml:Point><gml:coordinates>150.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="107"><gml:pointProperty><gml:Point><gml:coordinates>160.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="108"><gml:pointProperty><gml:Point><gml:coordinates>150.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="109"><gml:pointProperty><gml:Point><gml:coordinates>160.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="110"><gml:pointProperty><gml:Point><gml:coordinates>150.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="111"><gml:pointProperty><gml:Point><gml:coordinates>160.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="112"><gml:pointProperty><gml:Point><gml:coordinates>150.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="113"><gml:pointProperty><gml:Point><gml:coordinates>140.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="114"><gml:pointProperty><gml:Point><gml:coordinates>170.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="115"><gml:pointProperty><gml:Point><gml:coordinates>170.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="116"><gml:pointProperty><gml:Point><gml:coordinates>170.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="117"><gml:pointProperty><gml:Point><gml:coordinates>170.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="118"><gml:pointProperty><gml:Point><gml:coordinates>170.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="119"><gml:pointProperty><gml:Point><gml:coordinates>160.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="120"><gml:pointProperty><gml:Point><gml:coordinates>150.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="121"><gml:pointProperty><gml:Point><gml:coordinates>140.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="122"><gml:pointProperty><gml:Point><gml:coordinates>140.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="123"><gml:pointProperty><gml:Point><gml:coordinates>140.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="124"><gml:pointProperty><gml:Point><gml:coordinates>140.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="125"><gml:pointProperty><gml:Point><gml:coordinates>170.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="126"><gml:pointProperty><gml:Point><gml:coordinates>170.000,120.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="127"><gml:pointProperty><gml:Point><gml:coordinates>160.000,120.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="128"><gml:pointProperty><gml:Point><gml:coordinates>150.000,120.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="129"><gml:pointProperty><gml:Point><gml:coordinates>140.000,120.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="130"><gml:pointProperty><gml:Point><gml:coordinates>140.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="131"><gml:pointProperty><gml:Point><gml:coordinates>110.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="132"><gml:pointProperty><gml:Point><gml:coordinates>120.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="133"><gml:pointProperty><gml:Point><gml:coordinates>130.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="134"><gml:pointProperty><gml:Point><gml:coordinates>140.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="135"><gml:pointProperty><gml:Point><gml:coordinates>140.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="136"><gml:pointProperty><gml:Point><gml:coordinates>130.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="137"><gml:pointProperty><gml:Point><gml:coordinates>120.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="138"><gml:pointProperty><gml:Point><gml:coordinates>110.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="139"><gml:pointProperty><gml:Point><gml:coordinates>170.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="140"><gml:pointProperty><gml:Point><gml:coordinates>180.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="141"><gml:pointProperty><gml:Point><gml:coordinates>190.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="142"><gml:pointProperty><gml:Point><gml:coordinates>200.000,30.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="143"><gml:pointProperty><gml:Point><gml:coordinates>200.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="144"><gml:pointProperty><gml:Point><gml:coordinates>190.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="145"><gml:pointProperty><gml:Point><gml:coordinates>180.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="146"><gml:pointProperty><gml:Point><gml:coordinates>170.000,40.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="147"><gml:pointProperty><gml:Point><gml:coordinates>140.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="148"><gml:pointProperty><gml:Point><gml:coordinates>130.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="149"><gml:pointProperty><gml:Point><gml:coordinates>120.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="150"><gml:pointProperty><gml:Point><gml:coordinates>110.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="151"><gml:pointProperty><gml:Point><gml:coordinates>200.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="152"><gml:pointProperty><gml:Point><gml:coordinates>190.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="153"><gml:pointProperty><gml:Point><gml:coordinates>180.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="154"><gml:pointProperty><gml:Point><gml:coordinates>170.000,50.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="155"><gml:pointProperty><gml:Point><gml:coordinates>130.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="156"><gml:pointProperty><gml:Point><gml:coordinates>120.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="157"><gml:pointProperty><gml:Point><gml:coordinates>110.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="158"><gml:pointProperty><gml:Point><gml:coordinates>200.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="159"><gml:pointProperty><gml:Point><gml:coordinates>190.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="160"><gml:pointProperty><gml:Point><gml:coordinates>180.000,60.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="161"><gml:pointProperty><gml:Point><gml:coordinates>130.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="162"><gml:pointProperty><gml:Point><gml:coordinates>120.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="163"><gml:pointProperty><gml:Point><gml:coordinates>110.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="164"><gml:pointProperty><gml:Point><gml:coordinates>200.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="165"><gml:pointProperty><gml:Point><gml:coordinates>190.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="166"><gml:pointProperty><gml:Point><gml:coordinates>180.000,70.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="167"><gml:pointProperty><gml:Point><gml:coordinates>130.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="168"><gml:pointProperty><gml:Point><gml:coordinates>120.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="169"><gml:pointProperty><gml:Point><gml:coordinates>110.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="170"><gml:pointProperty><gml:Point><gml:coordinates>200.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="171"><gml:pointProperty><gml:Point><gml:coordinates>190.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="172"><gml:pointProperty><gml:Point><gml:coordinates>180.000,80.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="173"><gml:pointProperty><gml:Point><gml:coordinates>130.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="174"><gml:pointProperty><gml:Point><gml:coordinates>120.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="175"><gml:pointProperty><gml:Point><gml:coordinates>110.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="176"><gml:pointProperty><gml:Point><gml:coordinates>200.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="177"><gml:pointProperty><gml:Point><gml:coordinates>190.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="178"><gml:pointProperty><gml:Point><gml:coordinates>180.000,90.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="179"><gml:pointProperty><gml:Point><gml:coordinates>130.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="180"><gml:pointProperty><gml:Point><gml:coordinates>120.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="181"><gml:pointProperty><gml:Point><gml:coordinates>110.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="182"><gml:pointProperty><gml:Point><gml:coordinates>200.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="183"><gml:pointProperty><gml:Point><gml:coordinates>190.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="184"><gml:pointProperty><gml:Point><gml:coordinates>180.000,100.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="185"><gml:pointProperty><gml:Point><gml:coordinates>130.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="186"><gml:pointProperty><gml:Point><gml:coordinates>120.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="187"><gml:pointProperty><gml:Point><gml:coordinates>110.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="188"><gml:pointProperty><gml:Point><gml:coordinates>200.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="189"><gml:pointProperty><gml:Point><gml:coordinates>190.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="190"><gml:pointProperty><gml:Point><gml:coordinates>180.000,110.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="191"><gml:pointProperty><gml:Point><gml:coordinates>20.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="192"><gml:pointProperty><gml:Point><gml:coordinates>10.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="193"><gml:pointProperty><gml:Point><gml:coordinates>0.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="194"><gml:pointProperty><gml:Point><gml:coordinates>290.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="195"><gml:pointProperty><gml:Point><gml:coordinates>280.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="196"><gml:pointProperty><gml:Point><gml:coordinates>270.000,20.000</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
  </rcr:nodelist>
  <rcr:edgelist>
    <gml:Edge gml:id="197"><gml:directedNode orientation="-" xlink:href="#1"/><gml:directedNode orientation="+" xlink:href="#4"/></gml:Edge>
    <gml:Edge gml:id="198"><gml:directedNode orientation="-" xlink:href="#1"/><gml:directedNode orientation="+" xlink:href="#2"/></gml:Edge>
    <gml:Edge gml:id="199"><gml:directedNode orientation="-" xlink:href="#4"/><gml:directedNode orientation="+" xlink:href="#193"/></gml:Edge>
    <gml:Edge gml:id="200"><gml:directedNode orientation="-" xlink:href="#4"/><gml:directedNode orientation="+" xlink:href="#3"/></gml:Edge>
    <gml:Edge gml:id="201"><gml:directedNode orientation="-" xlink:href="#193"/><gml:directedNode orientation="+" xlink:href="#192"/></gml:Edge>
    <gml:Edge gml:id="202"><gml:directedNode orientation="-" xlink:href="#2"/><gml:directedNode orientation="+" xlink:href="#3"/></gml:Edge>
    <gml:Edge gml:id="203"><gml:directedNode orientation="-" xlink:href="#2"/><gml:directedNode orientation="+" xlink:href="#5"/></gml:Edge>
    <gml:Edge gml:id="204"><gml:directedNode orientation="-" xlink:href="#3"/><gml:directedNode orientation="+" xlink:href="#6"/></gml:Edge>
    <gml:Edge gml:id="205"><gml:directedNode orientation="-" xlink:href="#192"/><gml:directedNode orientation="+" xlink:href="#191"/></gml:Edge>
    <gml:Edge gml:id="206"><gml:directedNode orientation="-" xlink:href="#5"/><gml:directedNode orientation="+" xlink:href="#6"/></gml:Edge>
    <gml:Edge gml:id="207"><gml:directedNode orientation="-" xlink:href="#5"/><gml:directedNode orientation="+" xlink:href="#7"/></gml:Edge>
    <gml:Edge gml:id="208"><gml:directedNode orientation="-" xlink:href="#6"/><gml:directedNode orientation="+" xlink:href="#191"/></gml:Edge>
    <gml:Edge gml:id="209"><gml:directedNode orientation="-" xlink:href="#6"/><gml:directedNode orientation="+" xlink:href="#8"/></gml:Edge>
    <gml:Edge gml:id="210"><gml:directedNode orientation="-" xlink:href="#7"/><gml:directedNode orientation="+" xlink:href="#8"/></gml:Edge>
    <gml:Edge gml:id="211"><gml:directedNode orientation="-" xlink:href="#7"/><gml:directedNode orientation="+" xlink:href="#9"/></gml:Edge>
    <gml:Edge gml:id="212"><gml:directedNode orientation="-" xlink:href="#8"/><gml:directedNode orientation="+" xlink:href="#10"/></gml:Edge>
    <gml:Edge gml:id="213"><gml:directedNode orientation="-" xlink:href="#9"/><gml:directedNode orientation="+" xlink:href="#10"/></gml:Edge>
    <gml:Edge gml:id="214"><gml:directedNode orientation="-" xlink:href="#9"/><gml:directedNode orientation="+" xlink:href="#11"/></gml:Edge>
    <gml:Edge gml:id="215"><gml:directedNode orientation="-" xlink:href="#10"/><gml:directedNode orientation="+" xlink:href="#12"/></gml:Edge>
    <gml:Edge gml:id="216"><gml:directedNode orientation="-" xlink:href="#11"/><gml:directedNode orientation="+" xlink:href="#12"/></gml:Edge>
    <gml:Edge gml:id="217"><gml:directedNode orientation="-" xlink:href="#11"/><gml:directedNode orientation="+" xlink:href="#13"/></gml:Edge>
    <gml:Edge gml:id="218"><gml:directedNode orientation="-" xlink:href="#12"/><gml:directedNode orientation="+" xlink:href="#14"/></gml:Edge>
    <gml:Edge gml:id="219"><gml:directedNode orientation="-" xlink:href="#13"/><gml:directedNode orientation="+" xlink:href="#14"/></gml:Edge>
    <gml:Edge gml:id="220"><gml:directedNode orientation="-" xlink:href="#13"/><gml:directedNode orientation="+" xlink:href="#15"/></gml:Edge>
    <gml:Edge gml:id="221"><gml:directedNode orientation="-" xlink:href="#14"/><gml:directedNode orientation="+" xlink:href="#16"/></gml:Edge>
    <gml:Edge gml:id="222"><gml:directedNode orientation="-" xlink:href="#15"/><gml:directedNode orientation="+" xlink:href="#16"/></gml:Edge>
    <gml:Edge gml:id="223"><gml:directedNode orientation="-" xlink:href="#15"/><gml:directedNode orientation="+" xlink:href="#17"/></gml:Edge>
    <gml:Edge gml:id="224"><gml:directedNode orientation="-" xlink:href="#16"/><gml:directedNode orientation="+" xlink:href="#18"/></gml:Edge>
    <gml:Edge gml:id="225"><gml:directedNode orientation="-" xlink:href="#17"/><gml:directedNode orientation="+" xlink:href="#18"/></gml:Edge>
    <gml:Edge gml:id="226"><gml:directedNode orientation="-" xlink:href="#17"/><gml:directedNode orientation="+" xlink:href="#19"/></gml:Edge>
    <gml:Edge gml:id="227"><gml:directedNode orientation="-" xlink:href="#18"/><gml:directedNode orientation="+" xlink:href="#20"/></gml:Edge>
    <gml:Edge gml:id="228"><gml:directedNode orientation="-" xlink:href="#19"/><gml:directedNode orientation="+" xlink:href="#20"/></gml:Edge>
    <gml:Edge gml:id="229"><gml:directedNode orientation="-" xlink:href="#19"/><gml:directedNode orientation="+" xlink:href="#21"/></gml:Edge>
    <gml:Edge gml:id="230"><gml:directedNode orientation="-" xlink:href="#20"/><gml:directedNode orientation="+" xlink:href="#64"/></gml:Edge>
    <gml:Edge gml:id="231"><gml:directedNode orientation="-" xlink:href="#20"/><gml:directedNode orientation="+" xlink:href="#22"/></gml:Edge>
    <gml:Edge gml:id="232"><gml:directedNode orientation="-" xlink:href="#64"/><gml:directedNode orientation="+" xlink:href="#66"/></gml:Edge>
    <gml:Edge gml:id="233"><gml:directedNode orientation="-" xlink:href="#64"/><gml:directedNode orientation="+" xlink:href="#63"/></gml:Edge>
    <gml:Edge gml:id="234"><gml:directedNode orientation="-" xlink:href="#66"/><gml:directedNode orientation="+" xlink:href="#68"/></gml:Edge>
    <gml:Edge gml:id="235"><gml:directedNode orientation="-" xlink:href="#66"/><gml:directedNode orientation="+" xlink:href="#65"/></gml:Edge>
    <gml:Edge gml:id="236"><gml:directedNode orientation="-" xlink:href="#68"/><gml:directedNode orientation="+" xlink:href="#70"/></gml:Edge>
    <gml:Edge gml:id="237"><gml:directedNode orientation="-" xlink:href="#68"/><gml:directedNode orientation="+" xlink:href="#67"/></gml:Edge>
    <gml:Edge gml:id="238"><gml:directedNode orientation="-" xlink:href="#70"/><gml:directedNode orientation="+" xlink:href="#72"/></gml:Edge>
    <gml:Edge gml:id="239"><gml:directedNode orientation="-" xlink:href="#70"/><gml:directedNode orientation="+" xlink:href="#69"/></gml:Edge>
    <gml:Edge gml:id="240"><gml:directedNode orientation="-" xlink:href="#72"/><gml:directedNode orientation="+" xlink:href="#74"/></gml:Edge>
    <gml:Edge gml:id="241"><gml:directedNode orientation="-" xlink:href="#72"/><gml:directedNode orientation="+" xlink:href="#71"/></gml:Edge>
    <gml:Edge gml:id="242"><gml:directedNode orientation="-" xlink:href="#74"/><gml:directedNode orientation="+" xlink:href="#76"/></gml:Edge>
    <gml:Edge gml:id="243"><gml:directedNode orientation="-" xlink:href="#74"/><gml:directedNode orientation="+" xlink:href="#73"/></gml:Edge>
    <gml:Edge gml:id="244"><gml:directedNode orientation="-" xlink:href="#76"/><gml:directedNode orientation="+" xlink:href="#78"/></gml:Edge>
    <gml:Edge gml:id="245"><gml:directedNode orientation="-" xlink:href="#76"/><gml:directedNode orientation="+" xlink:href="#75"/></gml:Edge>
    <gml:Edge gml:id="246"><gml:directedNode orientation="-" xlink:href="#78"/><gml:directedNode orientation="+" xlink:href="#80"/></gml:Edge>
    <gml:Edge gml:id="247"><gml:directedNode orientation="-" xlink:href="#78"/><gml:directedNode orientation="+" xlink:href="#77"/></gml:Edge>
    <gml:Edge gml:id="248"><gml:directedNode orientation="-" xlink:href="#80"/><gml:directedNode orientation="+" xlink:href="#82"/></gml:Edge>
    <gml:Edge gml:id="249"><gml:directedNode orientation="-" xlink:href="#80"/><gml:directedNode orientation="+" xlink:href="#79"/></gml:Edge>
    <gml:Edge gml:id="250"><gml:directedNode orientation="-" xlink:href="#82"/><gml:directedNode orientation="+" xlink:href="#81"/></gml:Edge>
    <gml:Edge gml:id="251"><gml:directedNode orientation="-" xlink:href="#21"/><gml:directedNode orientation="+" xlink:href="#22"/></gml:Edge>
    <gml:Edge gml:id="252"><gml:directedNode orientation="-" xlink:href="#21"/><gml:directedNode orientation="+" xlink:href="#23"/></gml:Edge>
    <gml:Edge gml:id="253"><gml:directedNode orientation="-" xlink:href="#22"/><gml:directedNode orientation="+" xlink:href="#63"/></gml:Edge>
    <gml:Edge gml:id="254"><gml:directedNode orientation="-" xlink:href="#22"/><gml:directedNode orientation="+" xlink:href="#24"/></gml:Edge>
    <gml:Edge gml:id="255"><gml:directedNode orientation="-" xlink:href="#63"/><gml:directedNode orientation="+" xlink:href="#65"/></gml:Edge>
    <gml:Edge gml:id="256"><gml:directedNode orientation="-" xlink:href="#65"/><gml:directedNode orientation="+" xlink:href="#67"/></gml:Edge>
    <gml:Edge gml:id="257"><gml:directedNode orientation="-" xlink:href="#65"/><gml:directedNode orientation="+" xlink:href="#131"/></gml:Edge>
    <gml:Edge gml:id="258"><gml:directedNode orientation="-" xlink:href="#67"/><gml:directedNode orientation="+" xlink:href="#69"/></gml:Edge>
    <gml:Edge gml:id="259"><gml:directedNode orientation="-" xlink:href="#67"/><gml:directedNode orientation="+" xlink:href="#138"/></gml:Edge>
    <gml:Edge gml:id="260"><gml:directedNode orientation="-" xlink:href="#69"/><gml:directedNode orientation="+" xlink:href="#71"/></gml:Edge>
    <gml:Edge gml:id="261"><gml:directedNode orientation="-" xlink:href="#69"/><gml:directedNode orientation="+" xlink:href="#150"/></gml:Edge>
    <gml:Edge gml:id="262"><gml:directedNode orientation="-" xlink:href="#71"/><gml:directedNode orientation="+" xlink:href="#73"/></gml:Edge>
    <gml:Edge gml:id="263"><gml:directedNode orientation="-" xlink:href="#71"/><gml:directedNode orientation="+" xlink:href="#157"/></gml:Edge>
    <gml:Edge gml:id="264"><gml:directedNode orientation="-" xlink:href="#73"/><gml:directedNode orientation="+" xlink:href="#75"/></gml:Edge>
    <gml:Edge gml:id="265"><gml:directedNode orientation="-" xlink:href="#73"/><gml:directedNode orientation="+" xlink:href="#163"/></gml:Edge>
    <gml:Edge gml:id="266"><gml:directedNode orientation="-" xlink:href="#75"/><gml:directedNode orientation="+" xlink:href="#77"/></gml:Edge>
    <gml:Edge gml:id="267"><gml:directedNode orientation="-" xlink:href="#75"/><gml:directedNode orientation="+" xlink:href="#169"/></gml:Edge>
    <gml:Edge gml:id="268"><gml:directedNode orientation="-" xlink:href="#77"/><gml:directedNode orientation="+" xlink:href="#79"/></gml:Edge>
    <gml:Edge gml:id="269"><gml:directedNode orientation="-" xlink:href="#77"/><gml:directedNode orientation="+" xlink:href="#175"/></gml:Edge>
    <gml:Edge gml:id="270"><gml:directedNode orientation="-" xlink:href="#79"/><gml:directedNode orientation="+" xlink:href="#81"/></gml:Edge>
    <gml:Edge gml:id="271"><gml:directedNode orientation="-" xlink:href="#79"/><gml:directedNode orientation="+" xlink:href="#181"/></gml:Edge>
    <gml:Edge gml:id="272"><gml:directedNode orientation="-" xlink:href="#81"/><gml:directedNode orientation="+" xlink:href="#187"/></gml:Edge>
    <gml:Edge gml:id="273"><gml:directedNode orientation="-" xlink:href="#23"/><gml:directedNode orientation="+" xlink:href="#24"/></gml:Edge>
    <gml:Edge gml:id="274"><gml:directedNode orientation="-" xlink:href="#23"/><gml:directedNode orientation="+" xlink:href="#25"/></gml:Edge>
    <gml:Edge gml:id="275"><gml:directedNode orientation="-" xlink:href="#24"/><gml:directedNode orientation="+" xlink:href="#26"/></gml:Edge>
    <gml:Edge gml:id="276"><gml:directedNode orientation="-" xlink:href="#131"/><gml:directedNode orientation="+" xlink:href="#132"/></gml:Edge>
    <gml:Edge gml:id="277"><gml:directedNode orientation="-" xlink:href="#138"/><gml:directedNode orientation="+" xlink:href="#137"/></gml:Edge>
    <gml:Edge gml:id="278"><gml:directedNode orientation="-" xlink:href="#150"/><gml:directedNode orientation="+" xlink:href="#149"/></gml:Edge>
    <gml:Edge gml:id="279"><gml:directedNode orientation="-" xlink:href="#157"/><gml:directedNode orientation="+" xlink:href="#156"/></gml:Edge>
    <gml:Edge gml:id="280"><gml:directedNode orientation="-" xlink:href="#163"/><gml:directedNode orientation="+" xlink:href="#162"/></gml:Edge>
    <gml:Edge gml:id="281"><gml:directedNode orientation="-" xlink:href="#169"/><gml:directedNode orientation="+" xlink:href="#168"/></gml:Edge>
    <gml:Edge gml:id="282"><gml:directedNode orientation="-" xlink:href="#175"/><gml:directedNode orientation="+" xlink:href="#174"/></gml:Edge>
    <gml:Edge gml:id="283"><gml:directedNode orientation="-" xlink:href="#181"/><gml:directedNode orientation="+" xlink:href="#180"/></gml:Edge>
    <gml:Edge gml:id="284"><gml:directedNode orientation="-" xlink:href="#187"/><gml:directedNode orientation="+" xlink:href="#186"/></gml:Edge>
    <gml:Edge gml:id="285"><gml:directedNode orientation="-" xlink:href="#25"/><gml:directedNode orientation="+" xlink:href="#26"/></gml:Edge>
    <gml:Edge gml:id="286"><gml:directedNode orientation="-" xlink:href="#25"/><gml:directedNode orientation="+" xlink:href="#27"/></gml:Edge>
    <gml:Edge gml:id="287"><gml:directedNode orientation="-" xlink:href="#26"/><gml:directedNode orientation="+" xlink:href="#28"/></gml:Edge>
    <gml:Edge gml:id="288"><gml:directedNode orientation="-" xlink:href="#132"/><gml:directedNode orientation="+" xlink:href="#133"/></gml:Edge>
    <gml:Edge gml:id="289"><gml:directedNode orientation="-" xlink:href="#137"/><gml:directedNode orientation="+" xlink:href="#136"/></gml:Edge>
    <gml:Edge gml:id="290"><gml:directedNode orientation="-" xlink:href="#149"/><gml:directedNode orientation="+" xlink:href="#148"/></gml:Edge>
    <gml:Edge gml:id="291"><gml:directedNode orientation="-" xlink:href="#156"/><gml:directedNode orientation="+" xlink:href="#155"/></gml:Edge>
    <gml:Edge gml:id="292"><gml:directedNode orientation="-" xlink:href="#162"/><gml:directedNode orientation="+" xlink:href="#161"/></gml:Edge>
    <gml:Edge gml:id="293"><gml:directedNode orientation="-" xlink:href="#168"/><gml:directedNode orientation="+" xlink:href="#167"/></gml:Edge>
    <gml:Edge gml:id="294"><gml:directedNode orientation="-" xlink:href="#174"/><gml:directedNode orientation="+" xlink:href="#173"/></gml:Edge>
    <gml:Edge gml:id="295"><gml:directedNode orientation="-" xlink:href="#180"/><gml:directedNode orientation="+" xlink:href="#179"/></gml:Edge>
    <gml:Edge gml:id="296"><gml:directedNode orientation="-" xlink:href="#186"/><gml:directedNode orientation="+" xlink:href="#185"/></gml:Edge>
    <gml:Edge gml:id="297"><gml:directedNode orientation="-" xlink:href="#27"/><gml:directedNode orientation="+" xlink:href="#28"/></gml:Edge>
    <gml:Edge gml:id="298"><gml:directedNode orientation="-" xlink:href="#27"/><gml:directedNode orientation="+" xlink:href="#29"/></gml:Edge>
    <gml:Edge gml:id="299"><gml:directedNode orientation="-" xlink:href="#28"/><gml:directedNode orientation="+" xlink:href="#30"/></gml:Edge>
    <gml:Edge gml:id="300"><gml:directedNode orientation="-" xlink:href="#133"/><gml:directedNode orientation="+" xlink:href="#134"/></gml:Edge>
    <gml:Edge gml:id="301"><gml:directedNode orientation="-" xlink:href="#136"/><gml:directedNode orientation="+" xlink:href="#135"/></gml:Edge>
    <gml:Edge gml:id="302"><gml:directedNode orientation="-" xlink:href="#148"/><gml:directedNode orientation="+" xlink:href="#147"/></gml:Edge>
    <gml:Edge gml:id="303"><gml:directedNode orientation="-" xlink:href="#155"/><gml:directedNode orientation="+" xlink:href="#113"/></gml:Edge>
    <gml:Edge gml:id="304"><gml:directedNode orientation="-" xlink:href="#161"/><gml:directedNode orientation="+" xlink:href="#124"/></gml:Edge>
    <gml:Edge gml:id="305"><gml:directedNode orientation="-" xlink:href="#167"/><gml:directedNode orientation="+" xlink:href="#123"/></gml:Edge>
    <gml:Edge gml:id="306"><gml:directedNode orientation="-" xlink:href="#173"/><gml:directedNode orientation="+" xlink:href="#122"/></gml:Edge>
    <gml:Edge gml:id="307"><gml:directedNode orientation="-" xlink:href="#179"/><gml:directedNode orientation="+" xlink:href="#121"/></gml:Edge>
    <gml:Edge gml:id="308"><gml:directedNode orientation="-" xlink:href="#185"/><gml:directedNode orientation="+" xlink:href="#130"/></gml:Edge>
    <gml:Edge gml:id="309"><gml:directedNode orientation="-" xlink:href="#29"/><gml:directedNode orientation="+" xlink:href="#30"/></gml:Edge>
    <gml:Edge gml:id="310"><gml:directedNode orientation="-" xlink:href="#29"/><gml:directedNode orientation="+" xlink:href="#31"/></gml:Edge>
    <gml:Edge gml:id="311"><gml:directedNode orientation="-" xlink:href="#30"/><gml:directedNode orientation="+" xlink:href="#32"/></gml:Edge>
    <gml:Edge gml:id="312"><gml:directedNode orientation="-" xlink:href="#134"/><gml:directedNode orientation="+" xlink:href="#135"/></gml:Edge>
    <gml:Edge gml:id="313"><gml:directedNode orientation="-" xlink:href="#135"/><gml:directedNode orientation="+" xlink:href="#147"/></gml:Edge>
    <gml:Edge gml:id="314"><gml:directedNode orientation="-" xlink:href="#147"/><gml:directedNode orientation="+" xlink:href="#113"/></gml:Edge>
    <gml:Edge gml:id="315"><gml:directedNode orientation="-" xlink:href="#113"/><gml:directedNode orientation="+" xlink:href="#124"/></gml:Edge>
    <gml:Edge gml:id="316"><gml:directedNode orientation="-" xlink:href="#113"/><gml:directedNode orientation="+" xlink:href="#112"/></gml:Edge>
    <gml:Edge gml:id="317"><gml:directedNode orientation="-" xlink:href="#124"/><gml:directedNode orientation="+" xlink:href="#123"/></gml:Edge>
    <gml:Edge gml:id="318"><gml:directedNode orientation="-" xlink:href="#123"/><gml:directedNode orientation="+" xlink:href="#122"/></gml:Edge>
    <gml:Edge gml:id="319"><gml:directedNode orientation="-" xlink:href="#122"/><gml:directedNode orientation="+" xlink:href="#121"/></gml:Edge>
    <gml:Edge gml:id="320"><gml:directedNode orientation="-" xlink:href="#121"/><gml:directedNode orientation="+" xlink:href="#130"/></gml:Edge>
    <gml:Edge gml:id="321"><gml:directedNode orientation="-" xlink:href="#121"/><gml:directedNode orientation="+" xlink:href="#120"/></gml:Edge>
    <gml:Edge gml:id="322"><gml:directedNode orientation="-" xlink:href="#130"/><gml:directedNode orientation="+" xlink:href="#129"/></gml:Edge>
    <gml:Edge gml:id="323"><gml:directedNode orientation="-" xlink:href="#129"/><gml:directedNode orientation="+" xlink:href="#128"/></gml:Edge>
    <gml:Edge gml:id="324"><gml:directedNode orientation="-" xlink:href="#31"/><gml:directedNode orientation="+" xlink:href="#32"/></gml:Edge>
    <gml:Edge gml:id="325"><gml:directedNode orientation="-" xlink:href="#31"/><gml:directedNode orientation="+" xlink:href="#33"/></gml:Edge>
    <gml:Edge gml:id="326"><gml:directedNode orientation="-" xlink:href="#32"/><gml:directedNode orientation="+" xlink:href="#104"/></gml:Edge>
    <gml:Edge gml:id="327"><gml:directedNode orientation="-" xlink:href="#32"/><gml:directedNode orientation="+" xlink:href="#34"/></gml:Edge>
    <gml:Edge gml:id="328"><gml:directedNode orientation="-" xlink:href="#104"/><gml:directedNode orientation="+" xlink:href="#106"/></gml:Edge>
    <gml:Edge gml:id="329"><gml:directedNode orientation="-" xlink:href="#104"/><gml:directedNode orientation="+" xlink:href="#103"/></gml:Edge>
    <gml:Edge gml:id="330"><gml:directedNode orientation="-" xlink:href="#106"/><gml:directedNode orientation="+" xlink:href="#108"/></gml:Edge>
    <gml:Edge gml:id="331"><gml:directedNode orientation="-" xlink:href="#106"/><gml:directedNode orientation="+" xlink:href="#105"/></gml:Edge>
    <gml:Edge gml:id="332"><gml:directedNode orientation="-" xlink:href="#108"/><gml:directedNode orientation="+" xlink:href="#110"/></gml:Edge>
    <gml:Edge gml:id="333"><gml:directedNode orientation="-" xlink:href="#108"/><gml:directedNode orientation="+" xlink:href="#107"/></gml:Edge>
    <gml:Edge gml:id="334"><gml:directedNode orientation="-" xlink:href="#110"/><gml:directedNode orientation="+" xlink:href="#112"/></gml:Edge>
    <gml:Edge gml:id="335"><gml:directedNode orientation="-" xlink:href="#110"/><gml:directedNode orientation="+" xlink:href="#109"/></gml:Edge>
    <gml:Edge gml:id="336"><gml:directedNode orientation="-" xlink:href="#112"/><gml:directedNode orientation="+" xlink:href="#111"/></gml:Edge>
    <gml:Edge gml:id="337"><gml:directedNode orientation="-" xlink:href="#120"/><gml:directedNode orientation="+" xlink:href="#119"/></gml:Edge>
    <gml:Edge gml:id="338"><gml:directedNode orientation="-" xlink:href="#128"/><gml:directedNode orientation="+" xlink:href="#127"/></gml:Edge>
    <gml:Edge gml:id="339"><gml:directedNode orientation="-" xlink:href="#33"/><gml:directedNode orientation="+" xlink:href="#34"/></gml:Edge>
    <gml:Edge gml:id="340"><gml:directedNode orientation="-" xlink:href="#33"/><gml:directedNode orientation="+" xlink:href="#35"/></gml:Edge>
    <gml:Edge gml:id="341"><gml:directedNode orientation="-" xlink:href="#34"/><gml:directedNode orientation="+" xlink:href="#103"/></gml:Edge>
    <gml:Edge gml:id="342"><gml:directedNode orientation="-" xlink:href="#34"/><gml:directedNode orientation="+" xlink:href="#36"/></gml:Edge>
    <gml:Edge gml:id="343"><gml:directedNode orientation="-" xlink:href="#103"/><gml:directedNode orientation="+" xlink:href="#105"/></gml:Edge>
    <gml:Edge gml:id="344"><gml:directedNode orientation="-" xlink:href="#105"/><gml:directedNode orientation="+" xlink:href="#107"/></gml:Edge>
    <gml:Edge gml:id="345"><gml:directedNode orientation="-" xlink:href="#107"/><gml:directedNode orientation="+" xlink:href="#109"/></gml:Edge>
    <gml:Edge gml:id="346"><gml:directedNode orientation="-" xlink:href="#109"/><gml:directedNode orientation="+" xlink:href="#111"/></gml:Edge>
    <gml:Edge gml:id="347"><gml:directedNode orientation="-" xlink:href="#111"/><gml:directedNode orientation="+" xlink:href="#114"/></gml:Edge>
    <gml:Edge gml:id="348"><gml:directedNode orientation="-" xlink:href="#119"/><gml:directedNode orientation="+" xlink:href="#118"/></gml:Edge>
    <gml:Edge gml:id="349"><gml:directedNode orientation="-" xlink:href="#127"/><gml:directedNode orientation="+" xlink:href="#126"/></gml:Edge>
    <gml:Edge gml:id="350"><gml:directedNode orientation="-" xlink:href="#35"/><gml:directedNode orientation="+" xlink:href="#36"/></gml:Edge>
    <gml:Edge gml:id="351"><gml:directedNode orientation="-" xlink:href="#35"/><gml:directedNode orientation="+" xlink:href="#37"/></gml:Edge>
    <gml:Edge gml:id="352"><gml:directedNode orientation="-" xlink:href="#36"/><gml:directedNode orientation="+" xlink:href="#38"/></gml:Edge>
    <gml:Edge gml:id="353"><gml:directedNode orientation="-" xlink:href="#139"/><gml:directedNode orientation="+" xlink:href="#146"/></gml:Edge>
    <gml:Edge gml:id="354"><gml:directedNode orientation="-" xlink:href="#139"/><gml:directedNode orientation="+" xlink:href="#140"/></gml:Edge>
    <gml:Edge gml:id="355"><gml:directedNode orientation="-" xlink:href="#146"/><gml:directedNode orientation="+" xlink:href="#154"/></gml:Edge>
    <gml:Edge gml:id="356"><gml:directedNode orientation="-" xlink:href="#146"/><gml:directedNode orientation="+" xlink:href="#145"/></gml:Edge>
    <gml:Edge gml:id="357"><gml:directedNode orientation="-" xlink:href="#154"/><gml:directedNode orientation="+" xlink:href="#114"/></gml:Edge>
    <gml:Edge gml:id="358"><gml:directedNode orientation="-" xlink:href="#154"/><gml:directedNode orientation="+" xlink:href="#153"/></gml:Edge>
    <gml:Edge gml:id="359"><gml:directedNode orientation="-" xlink:href="#114"/><gml:directedNode orientation="+" xlink:href="#115"/></gml:Edge>
    <gml:Edge gml:id="360"><gml:directedNode orientation="-" xlink:href="#114"/><gml:directedNode orientation="+" xlink:href="#160"/></gml:Edge>
    <gml:Edge gml:id="361"><gml:directedNode orientation="-" xlink:href="#115"/><gml:directedNode orientation="+" xlink:href="#116"/></gml:Edge>
    <gml:Edge gml:id="362"><gml:directedNode orientation="-" xlink:href="#115"/><gml:directedNode orientation="+" xlink:href="#166"/></gml:Edge>
    <gml:Edge gml:id="363"><gml:directedNode orientation="-" xlink:href="#116"/><gml:directedNode orientation="+" xlink:href="#117"/></gml:Edge>
    <gml:Edge gml:id="364"><gml:directedNode orientation="-" xlink:href="#116"/><gml:directedNode orientation="+" xlink:href="#172"/></gml:Edge>
    <gml:Edge gml:id="365"><gml:directedNode orientation="-" xlink:href="#117"/><gml:directedNode orientation="+" xlink:href="#118"/></gml:Edge>
    <gml:Edge gml:id="366"><gml:directedNode orientation="-" xlink:href="#117"/><gml:directedNode orientation="+" xlink:href="#178"/></gml:Edge>
    <gml:Edge gml:id="367"><gml:directedNode orientation="-" xlink:href="#118"/><gml:directedNode orientation="+" xlink:href="#125"/></gml:Edge>
    <gml:Edge gml:id="368"><gml:directedNode orientation="-" xlink:href="#118"/><gml:directedNode orientation="+" xlink:href="#184"/></gml:Edge>
    <gml:Edge gml:id="369"><gml:directedNode orientation="-" xlink:href="#125"/><gml:directedNode orientation="+" xlink:href="#126"/></gml:Edge>
    <gml:Edge gml:id="370"><gml:directedNode orientation="-" xlink:href="#125"/><gml:directedNode orientation="+" xlink:href="#190"/></gml:Edge>
    <gml:Edge gml:id="371"><gml:directedNode orientation="-" xlink:href="#37"/><gml:directedNode orientation="+" xlink:href="#38"/></gml:Edge>
    <gml:Edge gml:id="372"><gml:directedNode orientation="-" xlink:href="#37"/><gml:directedNode orientation="+" xlink:href="#39"/></gml:Edge>
    <gml:Edge gml:id="373"><gml:directedNode orientation="-" xlink:href="#38"/><gml:directedNode orientation="+" xlink:href="#40"/></gml:Edge>
    <gml:Edge gml:id="374"><gml:directedNode orientation="-" xlink:href="#140"/><gml:directedNode orientation="+" xlink:href="#141"/></gml:Edge>
    <gml:Edge gml:id="375"><gml:directedNode orientation="-" xlink:href="#145"/><gml:directedNode orientation="+" xlink:href="#144"/></gml:Edge>
    <gml:Edge gml:id="376"><gml:directedNode orientation="-" xlink:href="#153"/><gml:directedNode orientation="+" xlink:href="#152"/></gml:Edge>
    <gml:Edge gml:id="377"><gml:directedNode orientation="-" xlink:href="#160"/><gml:directedNode orientation="+" xlink:href="#159"/></gml:Edge>
    <gml:Edge gml:id="378"><gml:directedNode orientation="-" xlink:href="#166"/><gml:directedNode orientation="+" xlink:href="#165"/></gml:Edge>
    <gml:Edge gml:id="379"><gml:directedNode orientation="-" xlink:href="#172"/><gml:directedNode orientation="+" xlink:href="#171"/></gml:Edge>
    <gml:Edge gml:id="380"><gml:directedNode orientation="-" xlink:href="#178"/><gml:directedNode orientation="+" xlink:href="#177"/></gml:Edge>
    <gml:Edge gml:id="381"><gml:directedNode orientation="-" xlink:href="#184"/><gml:directedNode orientation="+" xlink:href="#183"/></gml:Edge>
    <gml:Edge gml:id="382"><gml:directedNode orientation="-" xlink:href="#190"/><gml:directedNode orientation="+" xlink:href="#189"/></gml:Edge>
    <gml:Edge gml:id="383"><gml:directedNode orientation="-" xlink:href="#39"/><gml:directedNode orientation="+" xlink:href="#40"/></gml:Edge>
    <gml:Edge gml:id="384"><gml:directedNode orientation="-" xlink:href="#39"/><gml:directedNode orientation="+" xlink:href="#41"/></gml:Edge>
    <gml:Edge gml:id="385"><gml:directedNode orientation="-" xlink:href="#40"/><gml:directedNode orientation="+" xlink:href="#42"/></gml:Edge>
    <gml:Edge gml:id="386"><gml:directedNode orientation="-" xlink:href="#141"/><gml:directedNode orientation="+" xlink:href="#142"/></gml:Edge>
    <gml:Edge gml:id="387"><gml:directedNode orientation="-" xlink:href="#144"/><gml:directedNode orientation="+" xlink:href="#143"/></gml:Edge>
    <gml:Edge gml:id="388"><gml:directedNode orientation="-" xlink:href="#152"/><gml:directedNode orientation="+" xlink:href="#151"/></gml:Edge>
    <gml:Edge gml:id="389"><gml:directedNode orientation="-" xlink:href="#159"/><gml:directedNode orientation="+" xlink:href="#158"/></gml:Edge>
    <gml:Edge gml:id="390"><gml:directedNode orientation="-" xlink:href="#165"/><gml:directedNode orientation="+" xlink:href="#164"/></gml:Edge>
    <gml:Edge gml:id="391"><gml:directedNode orientation="-" xlink:href="#171"/><gml:directedNode orientation="+" xlink:href="#170"/></gml:Edge>
    <gml:Edge gml:id="392"><gml:directedNode orientation="-" xlink:href="#177"/><gml:directedNode orientation="+" xlink:href="#176"/></gml:Edge>
    <gml:Edge gml:id="393"><gml:directedNode orientation="-" xlink:href="#183"/><gml:directedNode orientation="+" xlink:href="#182"/></gml:Edge>
    <gml:Edge gml:id="394"><gml:directedNode orientation="-" xlink:href="#189"/><gml:directedNode orientation="+" xlink:href="#188"/></gml:Edge>
    <gml:Edge gml:id="395"><gml:directedNode orientation="-" xlink:href="#41"/><gml:directedNode orientation="+" xlink:href="#42"/></gml:Edge>
    <gml:Edge gml:id="396"><gml:directedNode orientation="-" xlink:href="#41"/><gml:directedNode orientation="+" xlink:href="#43"/></gml:Edge>
    <gml:Edge gml:id="397"><gml:directedNode orientation="-" xlink:href="#42"/><gml:directedNode orientation="+" xlink:href="#44"/></gml:Edge>
    <gml:Edge gml:id="398"><gml:directedNode orientation="-" xlink:href="#142"/><gml:directedNode orientation="+" xlink:href="#86"/></gml:Edge>
    <gml:Edge gml:id="399"><gml:directedNode orientation="-" xlink:href="#143"/><gml:directedNode orientation="+" xlink:href="#88"/></gml:Edge>
    <gml:Edge gml:id="400"><gml:directedNode orientation="-" xlink:href="#151"/><gml:directedNode orientation="+" xlink:href="#90"/></gml:Edge>
    <gml:Edge gml:id="401"><gml:directedNode orientation="-" xlink:href="#158"/><gml:directedNode orientation="+" xlink:href="#92"/></gml:Edge>
    <gml:Edge gml:id="402"><gml:directedNode orientation="-" xlink:href="#164"/><gml:directedNode orientation="+" xlink:href="#94"/></gml:Edge>
    <gml:Edge gml:id="403"><gml:directedNode orientation="-" xlink:href="#170"/><gml:directedNode orientation="+" xlink:href="#96"/></gml:Edge>
    <gml:Edge gml:id="404"><gml:directedNode orientation="-" xlink:href="#176"/><gml:directedNode orientation="+" xlink:href="#98"/></gml:Edge>
    <gml:Edge gml:id="405"><gml:directedNode orientation="-" xlink:href="#182"/><gml:directedNode orientation="+" xlink:href="#100"/></gml:Edge>
    <gml:Edge gml:id="406"><gml:directedNode orientation="-" xlink:href="#188"/><gml:directedNode orientation="+" xlink:href="#102"/></gml:Edge>
    <gml:Edge gml:id="407"><gml:directedNode orientation="-" xlink:href="#43"/><gml:directedNode orientation="+" xlink:href="#44"/></gml:Edge>
    <gml:Edge gml:id="408"><gml:directedNode orientation="-" xlink:href="#43"/><gml:directedNode orientation="+" xlink:href="#45"/></gml:Edge>
    <gml:Edge gml:id="409"><gml:directedNode orientation="-" xlink:href="#44"/><gml:directedNode orientation="+" xlink:href="#84"/></gml:Edge>
    <gml:Edge gml:id="410"><gml:directedNode orientation="-" xlink:href="#44"/><gml:directedNode orientation="+" xlink:href="#46"/></gml:Edge>
    <gml:Edge gml:id="411"><gml:directedNode orientation="-" xlink:href="#84"/><gml:directedNode orientation="+" xlink:href="#86"/></gml:Edge>
    <gml:Edge gml:id="412"><gml:directedNode orientation="-" xlink:href="#84"/><gml:directedNode orientation="+" xlink:href="#83"/></gml:Edge>
    <gml:Edge gml:id="413"><gml:directedNode orientation="-" xlink:href="#86"/><gml:directedNode orientation="+" xlink:href="#88"/></gml:Edge>
    <gml:Edge gml:id="414"><gml:directedNode orientation="-" xlink:href="#86"/><gml:directedNode orientation="+" xlink:href="#85"/></gml:Edge>
    <gml:Edge gml:id="415"><gml:directedNode orientation="-" xlink:href="#88"/><gml:directedNode orientation="+" xlink:href="#90"/></gml:Edge>
    <gml:Edge gml:id="416"><gml:directedNode orientation="-" xlink:href="#88"/><gml:directedNode orientation="+" xlink:href="#87"/></gml:Edge>
    <gml:Edge gml:id="417"><gml:directedNode orientation="-" xlink:href="#90"/><gml:directedNode orientation="+" xlink:href="#92"/></gml:Edge>
    <gml:Edge gml:id="418"><gml:directedNode orientation="-" xlink:href="#90"/><gml:directedNode orientation="+" xlink:href="#89"/></gml:Edge>
    <gml:Edge gml:id="419"><gml:directedNode orientation="-" xlink:href="#92"/><gml:directedNode orientation="+" xlink:href="#94"/></gml:Edge>
    <gml:Edge gml:id="420"><gml:directedNode orientation="-" xlink:href="#92"/><gml:directedNode orientation="+" xlink:href="#91"/></gml:Edge>
    <gml:Edge gml:id="421"><gml:directedNode orientation="-" xlink:href="#94"/><gml:directedNode orientation="+" xlink:href="#96"/></gml:Edge>
    <gml:Edge gml:id="422"><gml:directedNode orientation="-" xlink:href="#94"/><gml:directedNode orientation="+" xlink:href="#93"/></gml:Edge>
    <gml:Edge gml:id="423"><gml:directedNode orientation="-" xlink:href="#96"/><gml:directedNode orientation="+" xlink:href="#98"/></gml:Edge>
    <gml:Edge gml:id="424"><gml:directedNode orientation="-" xlink:href="#96"/><gml:directedNode orientation="+" xlink:href="#95"/></gml:Edge>
    <gml:Edge gml:id="425"><gml:directedNode orientation="-" xlink:href="#98"/><gml:directedNode orientation="+" xlink:href="#100"/></gml:Edge>
    <gml:Edge gml:id="426"><gml:directedNode orientation="-" xlink:href="#98"/><gml:directedNode orientation="+" xlink:href="#97"/></gml:Edge>
    <gml:Edge gml:id="427"><gml:directedNode orientation="-" xlink:href="#100"/><gml:directedNode orientation="+" xlink:href="#102"/></gml:Edge>
    <gml:Edge gml:id="428"><gml:directedNode orientation="-" xlink:href="#100"/><gml:directedNode orientation="+" xlink:href="#99"/></gml:Edge>
    <gml:Edge gml:id="429"><gml:directedNode orientation="-" xlink:href="#102"/><gml:directedNode orientation="+" xlink:href="#101"/></gml:Edge>
    <gml:Edge gml:id="430"><gml:directedNode orientation="-" xlink:href="#45"/><gml:directedNode orientation="+" xlink:href="#46"/></gml:Edge>
    <gml:Edge gml:id="431"><gml:directedNode orientation="-" xlink:href="#45"/><gml:directedNode orientation="+" xlink:href="#47"/></gml:Edge>
    <gml:Edge gml:id="432"><gml:directedNode orientation="-" xlink:href="#46"/><gml:directedNode orientation="+" xlink:href="#83"/></gml:Edge>
    <gml:Edge gml:id="433"><gml:directedNode orientation="-" xlink:href="#46"/><gml:directedNode orientation="+" xlink:href="#48"/></gml:Edge>
    <gml:Edge gml:id="434"><gml:directedNode orientation="-" xlink:href="#83"/><gml:directedNode orientation="+" xlink:href="#85"/></gml:Edge>
    <gml:Edge gml:id="435"><gml:directedNode orientation="-" xlink:href="#85"/><gml:directedNode orientation="+" xlink:href="#87"/></gml:Edge>
    <gml:Edge gml:id="436"><gml:directedNode orientation="-" xlink:href="#87"/><gml:directedNode orientation="+" xlink:href="#89"/></gml:Edge>
    <gml:Edge gml:id="437"><gml:directedNode orientation="-" xlink:href="#89"/><gml:directedNode orientation="+" xlink:href="#91"/></gml:Edge>
    <gml:Edge gml:id="438"><gml:directedNode orientation="-" xlink:href="#91"/><gml:directedNode orientation="+" xlink:href="#93"/></gml:Edge>
    <gml:Edge gml:id="439"><gml:directedNode orientation="-" xlink:href="#93"/><gml:directedNode orientation="+" xlink:href="#95"/></gml:Edge>
    <gml:Edge gml:id="440"><gml:directedNode orientation="-" xlink:href="#95"/><gml:directedNode orientation="+" xlink:href="#97"/></gml:Edge>
    <gml:Edge gml:id="441"><gml:directedNode orientation="-" xlink:href="#97"/><gml:directedNode orientation="+" xlink:href="#99"/></gml:Edge>
    <gml:Edge gml:id="442"><gml:directedNode orientation="-" xlink:href="#99"/><gml:directedNode orientation="+" xlink:href="#101"/></gml:Edge>
    <gml:Edge gml:id="443"><gml:directedNode orientation="-" xlink:href="#47"/><gml:directedNode orientation="+" xlink:href="#48"/></gml:Edge>
    <gml:Edge gml:id="444"><gml:directedNode orientation="-" xlink:href="#47"/><gml:directedNode orientation="+" xlink:href="#49"/></gml:Edge>
    <gml:Edge gml:id="445"><gml:directedNode orientation="-" xlink:href="#48"/><gml:directedNode orientation="+" xlink:href="#50"/></gml:Edge>
    <gml:Edge gml:id="446"><gml:directedNode orientation="-" xlink:href="#49"/><gml:directedNode orientation="+" xlink:href="#50"/></gml:Edge>
    <gml:Edge gml:id="447"><gml:directedNode orientation="-" xlink:href="#49"/><gml:directedNode orientation="+" xlink:href="#51"/></gml:Edge>
    <gml:Edge gml:id="448"><gml:directedNode orientation="-" xlink:href="#50"/><gml:directedNode orientation="+" xlink:href="#52"/></gml:Edge>
    <gml:Edge gml:id="449"><gml:directedNode orientation="-" xlink:href="#51"/><gml:directedNode orientation="+" xlink:href="#52"/></gml:Edge>
    <gml:Edge gml:id="450"><gml:directedNode orientation="-" xlink:href="#51"/><gml:directedNode orientation="+" xlink:href="#53"/></gml:Edge>
    <gml:Edge gml:id="451"><gml:directedNode orientation="-" xlink:href="#52"/><gml:directedNode orientation="+" xlink:href="#54"/></gml:Edge>
    <gml:Edge gml:id="452"><gml:directedNode orientation="-" xlink:href="#53"/><gml:directedNode orientation="+" xlink:href="#54"/></gml:Edge>
    <gml:Edge gml:id="453"><gml:directedNode orientation="-" xlink:href="#53"/><gml:directedNode orientation="+" xlink:href="#55"/></gml:Edge>
    <gml:Edge gml:id="454"><gml:directedNode orientation="-" xlink:href="#54"/><gml:directedNode orientation="+" xlink:href="#56"/></gml:Edge>
    <gml:Edge gml:id="455"><gml:directedNode orientation="-" xlink:href="#55"/><gml:directedNode orientation="+" xlink:href="#56"/></gml:Edge>
    <gml:Edge gml:id="456"><gml:directedNode orientation="-" xlink:href="#55"/><gml:directedNode orientation="+" xlink:href="#57"/></gml:Edge>
    <gml:Edge gml:id="457"><gml:directedNode orientation="-" xlink:href="#56"/><gml:directedNode orientation="+" xlink:href="#196"/></gml:Edge>
    <gml:Edge gml:id="458"><gml:directedNode orientation="-" xlink:href="#56"/><gml:directedNode orientation="+" xlink:href="#58"/></gml:Edge>
    <gml:Edge gml:id="459"><gml:directedNode orientation="-" xlink:href="#196"/><gml:directedNode orientation="+" xlink:href="#195"/></gml:Edge>
    <gml:Edge gml:id="460"><gml:directedNode orientation="-" xlink:href="#57"/><gml:directedNode orientation="+" xlink:href="#58"/></gml:Edge>
    <gml:Edge gml:id="461"><gml:directedNode orientation="-" xlink:href="#57"/><gml:directedNode orientation="+" xlink:href="#59"/></gml:Edge>
    <gml:Edge gml:id="462"><gml:directedNode orientation="-" xlink:href="#58"/><gml:directedNode orientation="+" xlink:href="#60"/></gml:Edge>
    <gml:Edge gml:id="463"><gml:directedNode orientation="-" xlink:href="#195"/><gml:directedNode orientation="+" xlink:href="#194"/></gml:Edge>
    <gml:Edge gml:id="464"><gml:directedNode orientation="-" xlink:href="#59"/><gml:directedNode orientation="+" xlink:href="#60"/></gml:Edge>
    <gml:Edge gml:id="465"><gml:directedNode orientation="-" xlink:href="#59"/><gml:directedNode orientation="+" xlink:href="#61"/></gml:Edge>
    <gml:Edge gml:id="466"><gml:directedNode orientation="-" xlink:href="#60"/><gml:directedNode orientation="+" xlink:href="#194"/></gml:Edge>
    <gml:Edge gml:id="467"><gml:directedNode orientation="-" xlink:href="#60"/><gml:directedNode orientation="+" xlink:href="#62"/></gml:Edge>
    <gml:Edge gml:id="468"><gml:directedNode orientation="-" xlink:href="#61"/><gml:directedNode orientation="+" xlink:href="#62"/></gml:Edge>
  </rcr:edgelist>
  <rcr:buildinglist>
    <rcr:building gml:id="524">
      <gml:Face rcr:floors="10" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#316"/>
        <gml:directedEdge orientation="+" xlink:href="#336" rcr:neighbour="523"/>
        <gml:directedEdge orientation="+" xlink:href="#347"/>
        <gml:directedEdge orientation="+" xlink:href="#359"/>
        <gml:directedEdge orientation="+" xlink:href="#361"/>
        <gml:directedEdge orientation="+" xlink:href="#363"/>
        <gml:directedEdge orientation="+" xlink:href="#365"/>
        <gml:directedEdge orientation="-" xlink:href="#348"/>
        <gml:directedEdge orientation="-" xlink:href="#337"/>
        <gml:directedEdge orientation="-" xlink:href="#321"/>
        <gml:directedEdge orientation="-" xlink:href="#319"/>
        <gml:directedEdge orientation="-" xlink:href="#318"/>
        <gml:directedEdge orientation="-" xlink:href="#317"/>
        <gml:directedEdge orientation="-" xlink:href="#315"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="525">
      <gml:Face rcr:floors="10" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#321"/>
        <gml:directedEdge orientation="+" xlink:href="#337"/>
        <gml:directedEdge orientation="+" xlink:href="#348"/>
        <gml:directedEdge orientation="+" xlink:href="#367"/>
        <gml:directedEdge orientation="+" xlink:href="#369"/>
        <gml:directedEdge orientation="-" xlink:href="#349"/>
        <gml:directedEdge orientation="-" xlink:href="#338"/>
        <gml:directedEdge orientation="-" xlink:href="#323"/>
        <gml:directedEdge orientation="-" xlink:href="#322"/>
        <gml:directedEdge orientation="-" xlink:href="#320"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="526">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#257"/>
        <gml:directedEdge orientation="+" xlink:href="#276"/>
        <gml:directedEdge orientation="+" xlink:href="#288"/>
        <gml:directedEdge orientation="+" xlink:href="#300"/>
        <gml:directedEdge orientation="+" xlink:href="#312"/>
        <gml:directedEdge orientation="-" xlink:href="#301"/>
        <gml:directedEdge orientation="-" xlink:href="#289"/>
        <gml:directedEdge orientation="-" xlink:href="#277"/>
        <gml:directedEdge orientation="-" xlink:href="#259"/>
        <gml:directedEdge orientation="-" xlink:href="#256" rcr:neighbour="501"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="527">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#354"/>
        <gml:directedEdge orientation="+" xlink:href="#374"/>
        <gml:directedEdge orientation="+" xlink:href="#386"/>
        <gml:directedEdge orientation="+" xlink:href="#398"/>
        <gml:directedEdge orientation="+" xlink:href="#413" rcr:neighbour="511"/>
        <gml:directedEdge orientation="-" xlink:href="#399"/>
        <gml:directedEdge orientation="-" xlink:href="#387"/>
        <gml:directedEdge orientation="-" xlink:href="#375"/>
        <gml:directedEdge orientation="-" xlink:href="#356"/>
        <gml:directedEdge orientation="-" xlink:href="#353"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="528">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#259"/>
        <gml:directedEdge orientation="+" xlink:href="#277"/>
        <gml:directedEdge orientation="+" xlink:href="#289"/>
        <gml:directedEdge orientation="+" xlink:href="#301"/>
        <gml:directedEdge orientation="+" xlink:href="#313"/>
        <gml:directedEdge orientation="-" xlink:href="#302"/>
        <gml:directedEdge orientation="-" xlink:href="#290"/>
        <gml:directedEdge orientation="-" xlink:href="#278"/>
        <gml:directedEdge orientation="-" xlink:href="#261"/>
        <gml:directedEdge orientation="-" xlink:href="#258" rcr:neighbour="502"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="529">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#356"/>
        <gml:directedEdge orientation="+" xlink:href="#375"/>
        <gml:directedEdge orientation="+" xlink:href="#387"/>
        <gml:directedEdge orientation="+" xlink:href="#399"/>
        <gml:directedEdge orientation="+" xlink:href="#415" rcr:neighbour="512"/>
        <gml:directedEdge orientation="-" xlink:href="#400"/>
        <gml:directedEdge orientation="-" xlink:href="#388"/>
        <gml:directedEdge orientation="-" xlink:href="#376"/>
        <gml:directedEdge orientation="-" xlink:href="#358"/>
        <gml:directedEdge orientation="-" xlink:href="#355"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="530">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#261"/>
        <gml:directedEdge orientation="+" xlink:href="#278"/>
        <gml:directedEdge orientation="+" xlink:href="#290"/>
        <gml:directedEdge orientation="+" xlink:href="#302"/>
        <gml:directedEdge orientation="+" xlink:href="#314"/>
        <gml:directedEdge orientation="-" xlink:href="#303"/>
        <gml:directedEdge orientation="-" xlink:href="#291"/>
        <gml:directedEdge orientation="-" xlink:href="#279"/>
        <gml:directedEdge orientation="-" xlink:href="#263"/>
        <gml:directedEdge orientation="-" xlink:href="#260" rcr:neighbour="503"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="531">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#358"/>
        <gml:directedEdge orientation="+" xlink:href="#376"/>
        <gml:directedEdge orientation="+" xlink:href="#388"/>
        <gml:directedEdge orientation="+" xlink:href="#400"/>
        <gml:directedEdge orientation="+" xlink:href="#417" rcr:neighbour="513"/>
        <gml:directedEdge orientation="-" xlink:href="#401"/>
        <gml:directedEdge orientation="-" xlink:href="#389"/>
        <gml:directedEdge orientation="-" xlink:href="#377"/>
        <gml:directedEdge orientation="-" xlink:href="#360"/>
        <gml:directedEdge orientation="-" xlink:href="#357"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="532">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#263"/>
        <gml:directedEdge orientation="+" xlink:href="#279"/>
        <gml:directedEdge orientation="+" xlink:href="#291"/>
        <gml:directedEdge orientation="+" xlink:href="#303"/>
        <gml:directedEdge orientation="+" xlink:href="#315"/>
        <gml:directedEdge orientation="-" xlink:href="#304"/>
        <gml:directedEdge orientation="-" xlink:href="#292"/>
        <gml:directedEdge orientation="-" xlink:href="#280"/>
        <gml:directedEdge orientation="-" xlink:href="#265"/>
        <gml:directedEdge orientation="-" xlink:href="#262" rcr:neighbour="504"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="533">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#360"/>
        <gml:directedEdge orientation="+" xlink:href="#377"/>
        <gml:directedEdge orientation="+" xlink:href="#389"/>
        <gml:directedEdge orientation="+" xlink:href="#401"/>
        <gml:directedEdge orientation="+" xlink:href="#419" rcr:neighbour="514"/>
        <gml:directedEdge orientation="-" xlink:href="#402"/>
        <gml:directedEdge orientation="-" xlink:href="#390"/>
        <gml:directedEdge orientation="-" xlink:href="#378"/>
        <gml:directedEdge orientation="-" xlink:href="#362"/>
        <gml:directedEdge orientation="-" xlink:href="#359"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="534">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#265"/>
        <gml:directedEdge orientation="+" xlink:href="#280"/>
        <gml:directedEdge orientation="+" xlink:href="#292"/>
        <gml:directedEdge orientation="+" xlink:href="#304"/>
        <gml:directedEdge orientation="+" xlink:href="#317"/>
        <gml:directedEdge orientation="-" xlink:href="#305"/>
        <gml:directedEdge orientation="-" xlink:href="#293"/>
        <gml:directedEdge orientation="-" xlink:href="#281"/>
        <gml:directedEdge orientation="-" xlink:href="#267"/>
        <gml:directedEdge orientation="-" xlink:href="#264" rcr:neighbour="505"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="535">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#362"/>
        <gml:directedEdge orientation="+" xlink:href="#378"/>
        <gml:directedEdge orientation="+" xlink:href="#390"/>
        <gml:directedEdge orientation="+" xlink:href="#402"/>
        <gml:directedEdge orientation="+" xlink:href="#421" rcr:neighbour="515"/>
        <gml:directedEdge orientation="-" xlink:href="#403"/>
        <gml:directedEdge orientation="-" xlink:href="#391"/>
        <gml:directedEdge orientation="-" xlink:href="#379"/>
        <gml:directedEdge orientation="-" xlink:href="#364"/>
        <gml:directedEdge orientation="-" xlink:href="#361"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="536">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#267"/>
        <gml:directedEdge orientation="+" xlink:href="#281"/>
        <gml:directedEdge orientation="+" xlink:href="#293"/>
        <gml:directedEdge orientation="+" xlink:href="#305"/>
        <gml:directedEdge orientation="+" xlink:href="#318"/>
        <gml:directedEdge orientation="-" xlink:href="#306"/>
        <gml:directedEdge orientation="-" xlink:href="#294"/>
        <gml:directedEdge orientation="-" xlink:href="#282"/>
        <gml:directedEdge orientation="-" xlink:href="#269"/>
        <gml:directedEdge orientation="-" xlink:href="#266" rcr:neighbour="506"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="537">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#364"/>
        <gml:directedEdge orientation="+" xlink:href="#379"/>
        <gml:directedEdge orientation="+" xlink:href="#391"/>
        <gml:directedEdge orientation="+" xlink:href="#403"/>
        <gml:directedEdge orientation="+" xlink:href="#423" rcr:neighbour="516"/>
        <gml:directedEdge orientation="-" xlink:href="#404"/>
        <gml:directedEdge orientation="-" xlink:href="#392"/>
        <gml:directedEdge orientation="-" xlink:href="#380"/>
        <gml:directedEdge orientation="-" xlink:href="#366"/>
        <gml:directedEdge orientation="-" xlink:href="#363"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="538">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#269"/>
        <gml:directedEdge orientation="+" xlink:href="#282"/>
        <gml:directedEdge orientation="+" xlink:href="#294"/>
        <gml:directedEdge orientation="+" xlink:href="#306"/>
        <gml:directedEdge orientation="+" xlink:href="#319"/>
        <gml:directedEdge orientation="-" xlink:href="#307"/>
        <gml:directedEdge orientation="-" xlink:href="#295"/>
        <gml:directedEdge orientation="-" xlink:href="#283"/>
        <gml:directedEdge orientation="-" xlink:href="#271"/>
        <gml:directedEdge orientation="-" xlink:href="#268" rcr:neighbour="507"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="539">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#366"/>
        <gml:directedEdge orientation="+" xlink:href="#380"/>
        <gml:directedEdge orientation="+" xlink:href="#392"/>
        <gml:directedEdge orientation="+" xlink:href="#404"/>
        <gml:directedEdge orientation="+" xlink:href="#425" rcr:neighbour="517"/>
        <gml:directedEdge orientation="-" xlink:href="#405"/>
        <gml:directedEdge orientation="-" xlink:href="#393"/>
        <gml:directedEdge orientation="-" xlink:href="#381"/>
        <gml:directedEdge orientation="-" xlink:href="#368"/>
        <gml:directedEdge orientation="-" xlink:href="#365"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="540">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#271"/>
        <gml:directedEdge orientation="+" xlink:href="#283"/>
        <gml:directedEdge orientation="+" xlink:href="#295"/>
        <gml:directedEdge orientation="+" xlink:href="#307"/>
        <gml:directedEdge orientation="+" xlink:href="#320"/>
        <gml:directedEdge orientation="-" xlink:href="#308"/>
        <gml:directedEdge orientation="-" xlink:href="#296"/>
        <gml:directedEdge orientation="-" xlink:href="#284"/>
        <gml:directedEdge orientation="-" xlink:href="#272"/>
        <gml:directedEdge orientation="-" xlink:href="#270" rcr:neighbour="508"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="541">
      <gml:Face rcr:floors="2" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#368"/>
        <gml:directedEdge orientation="+" xlink:href="#381"/>
        <gml:directedEdge orientation="+" xlink:href="#393"/>
        <gml:directedEdge orientation="+" xlink:href="#405"/>
        <gml:directedEdge orientation="+" xlink:href="#427" rcr:neighbour="518"/>
        <gml:directedEdge orientation="-" xlink:href="#406"/>
        <gml:directedEdge orientation="-" xlink:href="#394"/>
        <gml:directedEdge orientation="-" xlink:href="#382"/>
        <gml:directedEdge orientation="-" xlink:href="#370"/>
        <gml:directedEdge orientation="-" xlink:href="#367"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="542">
      <gml:Face rcr:floors="1" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#200" rcr:neighbour="469"/>
        <gml:directedEdge orientation="+" xlink:href="#204"/>
        <gml:directedEdge orientation="+" xlink:href="#208"/>
        <gml:directedEdge orientation="-" xlink:href="#205"/>
        <gml:directedEdge orientation="-" xlink:href="#201"/>
        <gml:directedEdge orientation="-" xlink:href="#199"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="543">
      <gml:Face rcr:floors="1" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#458" rcr:neighbour="496"/>
        <gml:directedEdge orientation="+" xlink:href="#462"/>
        <gml:directedEdge orientation="+" xlink:href="#466"/>
        <gml:directedEdge orientation="-" xlink:href="#463"/>
        <gml:directedEdge orientation="-" xlink:href="#459"/>
        <gml:directedEdge orientation="-" xlink:href="#457"/>
      </gml:Face>
    </rcr:building>
  </rcr:buildinglist>
  <rcr:roadlist>
    <rcr:road gml:id="469">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#198"/>
        <gml:directedEdge orientation="+" xlink:href="#202" rcr:neighbour="470"/>
        <gml:directedEdge orientation="-" xlink:href="#200" rcr:neighbour="542"/>
        <gml:directedEdge orientation="-" xlink:href="#197"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="470">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#203"/>
        <gml:directedEdge orientation="+" xlink:href="#206" rcr:neighbour="471"/>
        <gml:directedEdge orientation="-" xlink:href="#204"/>
        <gml:directedEdge orientation="-" xlink:href="#202" rcr:neighbour="469"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="471">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#207"/>
        <gml:directedEdge orientation="+" xlink:href="#210" rcr:neighbour="472"/>
        <gml:directedEdge orientation="-" xlink:href="#209"/>
        <gml:directedEdge orientation="-" xlink:href="#206" rcr:neighbour="470"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="472">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#211"/>
        <gml:directedEdge orientation="+" xlink:href="#213" rcr:neighbour="473"/>
        <gml:directedEdge orientation="-" xlink:href="#212"/>
        <gml:directedEdge orientation="-" xlink:href="#210" rcr:neighbour="471"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="473">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#214"/>
        <gml:directedEdge orientation="+" xlink:href="#216" rcr:neighbour="474"/>
        <gml:directedEdge orientation="-" xlink:href="#215"/>
        <gml:directedEdge orientation="-" xlink:href="#213" rcr:neighbour="472"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="474">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#217"/>
        <gml:directedEdge orientation="+" xlink:href="#219" rcr:neighbour="475"/>
        <gml:directedEdge orientation="-" xlink:href="#218"/>
        <gml:directedEdge orientation="-" xlink:href="#216" rcr:neighbour="473"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="475">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#220"/>
        <gml:directedEdge orientation="+" xlink:href="#222" rcr:neighbour="476"/>
        <gml:directedEdge orientation="-" xlink:href="#221"/>
        <gml:directedEdge orientation="-" xlink:href="#219" rcr:neighbour="474"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="476">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#223"/>
        <gml:directedEdge orientation="+" xlink:href="#225" rcr:neighbour="477"/>
        <gml:directedEdge orientation="-" xlink:href="#224"/>
        <gml:directedEdge orientation="-" xlink:href="#222" rcr:neighbour="475"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="477">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#226"/>
        <gml:directedEdge orientation="+" xlink:href="#228" rcr:neighbour="478"/>
        <gml:directedEdge orientation="-" xlink:href="#227"/>
        <gml:directedEdge orientation="-" xlink:href="#225" rcr:neighbour="476"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="478">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#229"/>
        <gml:directedEdge orientation="+" xlink:href="#251" rcr:neighbour="479"/>
        <gml:directedEdge orientation="-" xlink:href="#231" rcr:neighbour="499"/>
        <gml:directedEdge orientation="-" xlink:href="#228" rcr:neighbour="477"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="479">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#252"/>
        <gml:directedEdge orientation="+" xlink:href="#273" rcr:neighbour="480"/>
        <gml:directedEdge orientation="-" xlink:href="#254"/>
        <gml:directedEdge orientation="-" xlink:href="#251" rcr:neighbour="478"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="480">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#274"/>
        <gml:directedEdge orientation="+" xlink:href="#285" rcr:neighbour="481"/>
        <gml:directedEdge orientation="-" xlink:href="#275"/>
        <gml:directedEdge orientation="-" xlink:href="#273" rcr:neighbour="479"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="481">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#286"/>
        <gml:directedEdge orientation="+" xlink:href="#297" rcr:neighbour="482"/>
        <gml:directedEdge orientation="-" xlink:href="#287"/>
        <gml:directedEdge orientation="-" xlink:href="#285" rcr:neighbour="480"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="482">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#298"/>
        <gml:directedEdge orientation="+" xlink:href="#309" rcr:neighbour="483"/>
        <gml:directedEdge orientation="-" xlink:href="#299"/>
        <gml:directedEdge orientation="-" xlink:href="#297" rcr:neighbour="481"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="483">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#310"/>
        <gml:directedEdge orientation="+" xlink:href="#324" rcr:neighbour="484"/>
        <gml:directedEdge orientation="-" xlink:href="#311"/>
        <gml:directedEdge orientation="-" xlink:href="#309" rcr:neighbour="482"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="484">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#325"/>
        <gml:directedEdge orientation="+" xlink:href="#339" rcr:neighbour="485"/>
        <gml:directedEdge orientation="-" xlink:href="#327" rcr:neighbour="519"/>
        <gml:directedEdge orientation="-" xlink:href="#324" rcr:neighbour="483"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="485">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#340"/>
        <gml:directedEdge orientation="+" xlink:href="#350" rcr:neighbour="486"/>
        <gml:directedEdge orientation="-" xlink:href="#342"/>
        <gml:directedEdge orientation="-" xlink:href="#339" rcr:neighbour="484"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="486">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#351"/>
        <gml:directedEdge orientation="+" xlink:href="#371" rcr:neighbour="487"/>
        <gml:directedEdge orientation="-" xlink:href="#352"/>
        <gml:directedEdge orientation="-" xlink:href="#350" rcr:neighbour="485"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="487">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#372"/>
        <gml:directedEdge orientation="+" xlink:href="#383" rcr:neighbour="488"/>
        <gml:directedEdge orientation="-" xlink:href="#373"/>
        <gml:directedEdge orientation="-" xlink:href="#371" rcr:neighbour="486"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="488">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#384"/>
        <gml:directedEdge orientation="+" xlink:href="#395" rcr:neighbour="489"/>
        <gml:directedEdge orientation="-" xlink:href="#385"/>
        <gml:directedEdge orientation="-" xlink:href="#383" rcr:neighbour="487"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="489">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#396"/>
        <gml:directedEdge orientation="+" xlink:href="#407" rcr:neighbour="490"/>
        <gml:directedEdge orientation="-" xlink:href="#397"/>
        <gml:directedEdge orientation="-" xlink:href="#395" rcr:neighbour="488"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="490">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#408"/>
        <gml:directedEdge orientation="+" xlink:href="#430" rcr:neighbour="491"/>
        <gml:directedEdge orientation="-" xlink:href="#410" rcr:neighbour="509"/>
        <gml:directedEdge orientation="-" xlink:href="#407" rcr:neighbour="489"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="491">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#431"/>
        <gml:directedEdge orientation="+" xlink:href="#443" rcr:neighbour="492"/>
        <gml:directedEdge orientation="-" xlink:href="#433"/>
        <gml:directedEdge orientation="-" xlink:href="#430" rcr:neighbour="490"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="492">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#444"/>
        <gml:directedEdge orientation="+" xlink:href="#446" rcr:neighbour="493"/>
        <gml:directedEdge orientation="-" xlink:href="#445"/>
        <gml:directedEdge orientation="-" xlink:href="#443" rcr:neighbour="491"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="493">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#447"/>
        <gml:directedEdge orientation="+" xlink:href="#449" rcr:neighbour="494"/>
        <gml:directedEdge orientation="-" xlink:href="#448"/>
        <gml:directedEdge orientation="-" xlink:href="#446" rcr:neighbour="492"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="494">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#450"/>
        <gml:directedEdge orientation="+" xlink:href="#452" rcr:neighbour="495"/>
        <gml:directedEdge orientation="-" xlink:href="#451"/>
        <gml:directedEdge orientation="-" xlink:href="#449" rcr:neighbour="493"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="495">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#453"/>
        <gml:directedEdge orientation="+" xlink:href="#455" rcr:neighbour="496"/>
        <gml:directedEdge orientation="-" xlink:href="#454"/>
        <gml:directedEdge orientation="-" xlink:href="#452" rcr:neighbour="494"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="496">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#456"/>
        <gml:directedEdge orientation="+" xlink:href="#460" rcr:neighbour="497"/>
        <gml:directedEdge orientation="-" xlink:href="#458" rcr:neighbour="543"/>
        <gml:directedEdge orientation="-" xlink:href="#455" rcr:neighbour="495"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="497">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#461"/>
        <gml:directedEdge orientation="+" xlink:href="#464" rcr:neighbour="498"/>
        <gml:directedEdge orientation="-" xlink:href="#462"/>
        <gml:directedEdge orientation="-" xlink:href="#460" rcr:neighbour="496"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="498">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#465"/>
        <gml:directedEdge orientation="+" xlink:href="#468"/>
        <gml:directedEdge orientation="-" xlink:href="#467"/>
        <gml:directedEdge orientation="-" xlink:href="#464" rcr:neighbour="497"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="499">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#231" rcr:neighbour="478"/>
        <gml:directedEdge orientation="+" xlink:href="#253"/>
        <gml:directedEdge orientation="-" xlink:href="#233" rcr:neighbour="500"/>
        <gml:directedEdge orientation="-" xlink:href="#230"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="500">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#233" rcr:neighbour="499"/>
        <gml:directedEdge orientation="+" xlink:href="#255"/>
        <gml:directedEdge orientation="-" xlink:href="#235" rcr:neighbour="501"/>
        <gml:directedEdge orientation="-" xlink:href="#232"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="501">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#235" rcr:neighbour="500"/>
        <gml:directedEdge orientation="+" xlink:href="#256" rcr:neighbour="526"/>
        <gml:directedEdge orientation="-" xlink:href="#237" rcr:neighbour="502"/>
        <gml:directedEdge orientation="-" xlink:href="#234"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="502">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#237" rcr:neighbour="501"/>
        <gml:directedEdge orientation="+" xlink:href="#258" rcr:neighbour="528"/>
        <gml:directedEdge orientation="-" xlink:href="#239" rcr:neighbour="503"/>
        <gml:directedEdge orientation="-" xlink:href="#236"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="503">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#239" rcr:neighbour="502"/>
        <gml:directedEdge orientation="+" xlink:href="#260" rcr:neighbour="530"/>
        <gml:directedEdge orientation="-" xlink:href="#241" rcr:neighbour="504"/>
        <gml:directedEdge orientation="-" xlink:href="#238"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="504">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#241" rcr:neighbour="503"/>
        <gml:directedEdge orientation="+" xlink:href="#262" rcr:neighbour="532"/>
        <gml:directedEdge orientation="-" xlink:href="#243" rcr:neighbour="505"/>
        <gml:directedEdge orientation="-" xlink:href="#240"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="505">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#243" rcr:neighbour="504"/>
        <gml:directedEdge orientation="+" xlink:href="#264" rcr:neighbour="534"/>
        <gml:directedEdge orientation="-" xlink:href="#245" rcr:neighbour="506"/>
        <gml:directedEdge orientation="-" xlink:href="#242"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="506">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#245" rcr:neighbour="505"/>
        <gml:directedEdge orientation="+" xlink:href="#266" rcr:neighbour="536"/>
        <gml:directedEdge orientation="-" xlink:href="#247" rcr:neighbour="507"/>
        <gml:directedEdge orientation="-" xlink:href="#244"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="507">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#247" rcr:neighbour="506"/>
        <gml:directedEdge orientation="+" xlink:href="#268" rcr:neighbour="538"/>
        <gml:directedEdge orientation="-" xlink:href="#249" rcr:neighbour="508"/>
        <gml:directedEdge orientation="-" xlink:href="#246"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="508">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#249" rcr:neighbour="507"/>
        <gml:directedEdge orientation="+" xlink:href="#270" rcr:neighbour="540"/>
        <gml:directedEdge orientation="-" xlink:href="#250"/>
        <gml:directedEdge orientation="-" xlink:href="#248"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="509">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#410" rcr:neighbour="490"/>
        <gml:directedEdge orientation="+" xlink:href="#432"/>
        <gml:directedEdge orientation="-" xlink:href="#412" rcr:neighbour="510"/>
        <gml:directedEdge orientation="-" xlink:href="#409"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="510">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#412" rcr:neighbour="509"/>
        <gml:directedEdge orientation="+" xlink:href="#434"/>
        <gml:directedEdge orientation="-" xlink:href="#414" rcr:neighbour="511"/>
        <gml:directedEdge orientation="-" xlink:href="#411"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="511">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#414" rcr:neighbour="510"/>
        <gml:directedEdge orientation="+" xlink:href="#435"/>
        <gml:directedEdge orientation="-" xlink:href="#416" rcr:neighbour="512"/>
        <gml:directedEdge orientation="-" xlink:href="#413" rcr:neighbour="527"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="512">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#416" rcr:neighbour="511"/>
        <gml:directedEdge orientation="+" xlink:href="#436"/>
        <gml:directedEdge orientation="-" xlink:href="#418" rcr:neighbour="513"/>
        <gml:directedEdge orientation="-" xlink:href="#415" rcr:neighbour="529"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="513">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#418" rcr:neighbour="512"/>
        <gml:directedEdge orientation="+" xlink:href="#437"/>
        <gml:directedEdge orientation="-" xlink:href="#420" rcr:neighbour="514"/>
        <gml:directedEdge orientation="-" xlink:href="#417" rcr:neighbour="531"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="514">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#420" rcr:neighbour="513"/>
        <gml:directedEdge orientation="+" xlink:href="#438"/>
        <gml:directedEdge orientation="-" xlink:href="#422" rcr:neighbour="515"/>
        <gml:directedEdge orientation="-" xlink:href="#419" rcr:neighbour="533"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="515">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#422" rcr:neighbour="514"/>
        <gml:directedEdge orientation="+" xlink:href="#439"/>
        <gml:directedEdge orientation="-" xlink:href="#424" rcr:neighbour="516"/>
        <gml:directedEdge orientation="-" xlink:href="#421" rcr:neighbour="535"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="516">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#424" rcr:neighbour="515"/>
        <gml:directedEdge orientation="+" xlink:href="#440"/>
        <gml:directedEdge orientation="-" xlink:href="#426" rcr:neighbour="517"/>
        <gml:directedEdge orientation="-" xlink:href="#423" rcr:neighbour="537"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="517">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#426" rcr:neighbour="516"/>
        <gml:directedEdge orientation="+" xlink:href="#441"/>
        <gml:directedEdge orientation="-" xlink:href="#428" rcr:neighbour="518"/>
        <gml:directedEdge orientation="-" xlink:href="#425" rcr:neighbour="539"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="518">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#428" rcr:neighbour="517"/>
        <gml:directedEdge orientation="+" xlink:href="#442"/>
        <gml:directedEdge orientation="-" xlink:href="#429"/>
        <gml:directedEdge orientation="-" xlink:href="#427" rcr:neighbour="541"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="519">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#327" rcr:neighbour="484"/>
        <gml:directedEdge orientation="+" xlink:href="#341"/>
        <gml:directedEdge orientation="-" xlink:href="#329" rcr:neighbour="520"/>
        <gml:directedEdge orientation="-" xlink:href="#326"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="520">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#329" rcr:neighbour="519"/>
        <gml:directedEdge orientation="+" xlink:href="#343"/>
        <gml:directedEdge orientation="-" xlink:href="#331" rcr:neighbour="521"/>
        <gml:directedEdge orientation="-" xlink:href="#328"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="521">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#331" rcr:neighbour="520"/>
        <gml:directedEdge orientation="+" xlink:href="#344"/>
        <gml:directedEdge orientation="-" xlink:href="#333" rcr:neighbour="522"/>
        <gml:directedEdge orientation="-" xlink:href="#330"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="522">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#333" rcr:neighbour="521"/>
        <gml:directedEdge orientation="+" xlink:href="#345"/>
        <gml:directedEdge orientation="-" xlink:href="#335" rcr:neighbour="523"/>
        <gml:directedEdge orientation="-" xlink:href="#332"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="523">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#335" rcr:neighbour="522"/>
        <gml:directedEdge orientation="+" xlink:href="#346"/>
        <gml:directedEdge orientation="-" xlink:href="#336" rcr:neighbour="524"/>
        <gml:directedEdge orientation="-" xlink:href="#334"/>
      </gml:Face>
    </rcr:road>
  </rcr:roadlist>
</rcr:map>
