# placeholder: the spy is being written
