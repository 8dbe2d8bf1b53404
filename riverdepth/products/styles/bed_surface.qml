<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis minScale="1e+08" styleCategories="Symbology|Labeling|Rendering" hasScaleBasedVisibilityFlag="0" version="3.22.16-Białowieża" maxScale="0">
  <pipe-data-defined-properties>
    <Option type="Map">
      <Option name="name" value="" type="QString"/>
      <Option name="properties"/>
      <Option name="type" value="collection" type="QString"/>
    </Option>
  </pipe-data-defined-properties>
  <pipe>
    <provider>
      <resampling enabled="false" zoomedInResamplingMethod="nearestNeighbour" maxOversampling="2" zoomedOutResamplingMethod="nearestNeighbour"/>
    </provider>
    <rasterrenderer nodataColor="" opacity="0.9" type="singlebandpseudocolor" classificationMin="0" classificationMax="20" alphaBand="-1" band="1">
      <minMaxOrigin>
        <limits>None</limits>
        <extent>WholeRaster</extent>
        <statAccuracy>Estimated</statAccuracy>
        <cumulativeCutLower>0.02</cumulativeCutLower>
        <cumulativeCutUpper>0.98</cumulativeCutUpper>
        <stdDevFactor>2</stdDevFactor>
      </minMaxOrigin>
      <rastershader>
        <colorrampshader colorRampType="DISCRETE" minimumValue="0" labelPrecision="6" clip="0" maximumValue="20" classificationMode="1">
          <item value="0" alpha="255" label="dries (&lt; 0 m)" color="#c9b27c"/>
          <item value="2" alpha="255" label="0–2 m" color="#f1e51d"/>
          <item value="4" alpha="255" label="2–4 m" color="#b8de29"/>
          <item value="5" alpha="255" label="4–5 m" color="#7cd250"/>
          <item value="6" alpha="255" label="5–6 m" color="#4ac16d"/>
          <item value="7" alpha="255" label="6–7 m" color="#27ad81"/>
          <item value="8" alpha="255" label="7–8 m" color="#1f988b"/>
          <item value="9" alpha="255" label="8–9 m" color="#25838e"/>
          <item value="10" alpha="255" label="9–10 m" color="#2e6e8e"/>
          <item value="12" alpha="255" label="10–12 m" color="#39568c"/>
          <item value="15" alpha="255" label="12–15 m" color="#433d84"/>
          <item value="20" alpha="255" label="15–20 m" color="#482071"/>
          <item value="inf" alpha="255" label="> 20 m" color="#440154"/>
          <rampLegendSettings direction="0" suffix="" orientation="2" useContinuousLegend="1" maximumLabel="" minimumLabel="" prefix="">
            <numericFormat id="basic">
              <Option type="Map">
                <Option name="decimal_separator" value="" type="QChar"/>
                <Option name="decimals" value="6" type="int"/>
                <Option name="rounding_type" value="0" type="int"/>
                <Option name="show_plus" value="false" type="bool"/>
                <Option name="show_thousand_separator" value="true" type="bool"/>
                <Option name="show_trailing_zeros" value="false" type="bool"/>
                <Option name="thousand_separator" value="" type="QChar"/>
              </Option>
            </numericFormat>
          </rampLegendSettings>
        </colorrampshader>
      </rastershader>
    </rasterrenderer>
    <brightnesscontrast contrast="0" brightness="0" gamma="1"/>
    <huesaturation colorizeRed="255" colorizeGreen="128" colorizeBlue="128" invertColors="0" saturation="0" grayscaleMode="0" colorizeOn="0" colorizeStrength="100"/>
    <rasterresampler maxOversampling="2"/>
    <resamplingStage>resamplingFilter</resamplingStage>
  </pipe>
  <blendMode>0</blendMode>
</qgis>
