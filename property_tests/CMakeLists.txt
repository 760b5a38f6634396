# placeholder, filled by the property-test work
