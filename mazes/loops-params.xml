<Parameters SimTime="5000" KeyTime="3750"/>
