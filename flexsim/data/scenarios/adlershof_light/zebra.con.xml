<connections><crossing node="1523542379" edges="143308542#11" priority="true"/></connections>
