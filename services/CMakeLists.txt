# placeholder: services
