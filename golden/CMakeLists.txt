# placeholder, filled by the golden work
